using Math_Implementation;
using OpenTK.Graphics.OpenGL;

namespace GameApplication.Chapters.C08_TextureMapping;

// 1.8.13 Sorting Objects: the book's design sketch, with its bugs fixed (see docs/errata.md, 1.8).

/// <summary>Something attached to a <see cref="GameObject"/> that can update and render.</summary>
public class Component
{
    public GameObject? Owner;
    public virtual void Render() { }
    public virtual void Update(float deltaTime) { }
}

/// <summary>Triangles with optional normals and UVs, optionally textured; <see cref="UsingAlpha"/> puts it in the transparent pass.</summary>
public class MeshRenderer : Component
{
    public int textureHandle = -1;
    public bool UsingAlpha;
    protected readonly List<Vector3> vertices = [];
    protected readonly List<Vector3> normals = [];
    protected readonly List<Vector2> uvs = [];

    public MeshRenderer(IEnumerable<(Vector3 Position, Vector3? Normal, Vector2? Uv)> triangleVertices, int texture = -1, bool usingAlpha = false)
    {
        foreach (var (position, normal, uv) in triangleVertices)
        {
            vertices.Add(position);
            if (normal is { } n) normals.Add(n);
            if (uv is { } t) uvs.Add(t);
        }
        if (normals.Count != 0 && normals.Count != vertices.Count) throw new ArgumentException("give a normal for every vertex or for none");
        if (uvs.Count != 0 && uvs.Count != vertices.Count) throw new ArgumentException("give a UV for every vertex or for none");
        textureHandle = texture;
        UsingAlpha = usingAlpha;
    }

    public override void Render()
    {
        bool textured = textureHandle != -1;
        if (textured)
        {
            GL.Enable(EnableCap.Texture2D);
            GL.BindTexture(TextureTarget.Texture2D, textureHandle); // the book's sketch never binds it
        }
        GL.Begin(PrimitiveType.Triangles);
        for (int i = 0; i < vertices.Count; i++)
        {
            if (normals.Count > 0) GL.Normal3(normals[i].X, normals[i].Y, normals[i].Z);
            if (uvs.Count > 0 && textured) GL.TexCoord2(uvs[i].X, uvs[i].Y);
            GL.Vertex3(vertices[i].X, vertices[i].Y, vertices[i].Z);
        }
        GL.End();
        if (textured)
        {
            GL.BindTexture(TextureTarget.Texture2D, 0);
            GL.Disable(EnableCap.Texture2D);
        }
    }
}

/// <summary>A node of the scene: a local transform, components and children.</summary>
public class GameObject(string name)
{
    public string Name = name;
    public List<Component> Components = [];
    public GameObject? Parent;
    public List<GameObject> Children = [];
    public Matrix4 LocalTransform = new();

    /// <summary>Local to world: the parent's world transform times the local one (column vectors: the local applies first).</summary>
    public Matrix4 WorldTransform => Parent == null ? LocalTransform : Parent.WorldTransform * LocalTransform;

    public T AddComponent<T>(T component) where T : Component
    {
        component.Owner = this;
        Components.Add(component);
        return component;
    }

    public GameObject AddChild(GameObject child)
    {
        child.Parent = this;
        Children.Add(child);
        return child;
    }

    public void Update(float deltaTime)
    {
        foreach (var component in Components) component.Update(deltaTime);
        foreach (var child in Children) child.Update(deltaTime);
    }

    /// <summary>The opaque pass: every renderer that does not use alpha, in tree order.</summary>
    public void RenderSolid()
    {
        foreach (var component in Components)
        {
            if (component is MeshRenderer { UsingAlpha: false } renderer)
            {
                GL.PushMatrix();
                GL.MultMatrix(Matrix4.Transpose(WorldTransform).Matrix);
                renderer.Render();
                GL.PopMatrix();
            }
        }
        foreach (var child in Children) child.RenderSolid();
    }
}

/// <summary>A tree of game objects and a camera; renders opaque objects first, then transparent ones far to near.</summary>
public class Scene(string name)
{
    public string Name = name;
    public GameObject Root = new("Root");
    public Matrix4 View = new();

    /// <summary>When false, the transparent pass keeps tree order (to show why sorting is needed).</summary>
    public bool SortTransparent = true;

    public void Update(float deltaTime) => Root.Update(deltaTime);

    public void Render()
    {
        GL.LoadMatrix(Matrix4.Transpose(View).Matrix);
        Root.RenderSolid();
        List<RenderCommand> transparentObjects = CollectTransparent(Root);
        if (SortTransparent) SortList(transparentObjects);
        // The transparent pass needs blending, which the sketch never turns on.
        GL.Enable(EnableCap.Blend);
        GL.BlendFunc(BlendingFactorSrc.SrcAlpha, BlendingFactorDest.OneMinusSrcAlpha);
        foreach (var command in transparentObjects) command.Execute();
    }

    public class RenderCommand
    {
        public required MeshRenderer component;
        public required Matrix4 worldTransform;
        public float DistanceToCamera;

        public void Execute()
        {
            GL.PushMatrix();
            GL.MultMatrix(Matrix4.Transpose(worldTransform).Matrix);
            component.Render();
            GL.PopMatrix();
        }
    }

    /// <summary>Bubble sort, as the book asks: far to near (descending distance).</summary>
    public static void SortList(List<RenderCommand> list)
    {
        for (int pass = 0; pass < list.Count - 1; pass++)
            for (int i = 0; i < list.Count - 1 - pass; i++)
                if (list[i].DistanceToCamera < list[i + 1].DistanceToCamera)
                    (list[i], list[i + 1]) = (list[i + 1], list[i]);
    }

    /// <summary>The camera's world position: the translation of the inverse view matrix.</summary>
    public Vector3 CameraPosition => Matrix4.MultiplyPoint(Matrix4.Inverse(View), new Vector3(0, 0, 0));

    public List<RenderCommand> CollectTransparent(GameObject obj)
    {
        var result = new List<RenderCommand>();
        Vector3 cam = CameraPosition;
        foreach (var component in obj.Components)
        {
            if (component is MeshRenderer { UsingAlpha: true } renderer)
            {
                Vector3 position = Matrix4.MultiplyPoint(obj.WorldTransform, new Vector3(0, 0, 0));
                result.Add(new RenderCommand
                {
                    component = renderer,
                    worldTransform = obj.WorldTransform,
                    DistanceToCamera = (cam - position).Length,
                });
            }
        }
        foreach (var child in obj.Children) result.AddRange(CollectTransparent(child));
        return result;
    }
}
