global using NUnit.Framework;
global using GradingWorker;
