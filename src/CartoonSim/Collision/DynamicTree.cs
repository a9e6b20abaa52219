using System;
using System.Numerics;
using CartoonSim.Geometry;

namespace CartoonSim.Collision;

/// <summary>Receives the proxies a <see cref="DynamicTree"/> query finds; implement on a struct so the call inlines.</summary>
internal interface ITreeQueryCallback
{
    /// <summary>Called for each proxy whose fat AABB overlaps the query box; return false to stop the query.</summary>
    bool QueryCallback(int proxyId, int userData);
}

/// <summary>
/// A dynamic AABB tree (after Box2D): leaves hold fattened AABBs of proxies, internal nodes the union of their
/// children. Insertion descends by a surface-area cost, and AVL rotations keep the tree balanced. Nodes live in one
/// array of structs with a free list, so proxies are stable ids and a query allocates nothing. The broadphase keeps
/// one tree of static colliders; a second tree of moving proxies can later pair bodies with each other through the
/// same <see cref="Query"/> and the per-proxy <see cref="WasMoved"/> flag.
/// </summary>
internal sealed partial class DynamicTree
{
    /// <summary>The null node id.</summary>
    public const int NullNode = -1;

    /// <summary>Moving proxies get their fat AABB extended by this multiple of the displacement (predictive fattening).</summary>
    public const float DisplacementMultiplier = 2f;

    private const int StackCapacity = 256;

    private struct Node
    {
        public Aabb Aabb; // fat for leaves; union of children for internal nodes
        public int Parent; // next free node while on the free list
        public int Child1, Child2; // NullNode for leaves
        public int Height; // 0 for leaves, -1 while free
        public int UserData;
        public bool Moved;

        public readonly bool IsLeaf => Child1 == NullNode;
    }

    private Node[] _nodes;
    private int _root = NullNode;
    private int _nodeCount;
    private int _freeList;
    private int _proxyCount;
    private readonly float _margin;

    /// <summary>Creates an empty tree whose leaves are fattened by <paramref name="margin"/> metres on each side.</summary>
    public DynamicTree(float margin = 0.1f, int capacity = 16)
    {
        Validate.AtLeast(margin, 0f, nameof(margin));
        _margin = margin;
        _nodes = new Node[Math.Max(capacity, 2)];
        LinkFreeNodes(0);
    }

    /// <summary>Number of live proxies.</summary>
    public int ProxyCount => _proxyCount;

    /// <summary>Height of the tree (0 for a single leaf, -1 when empty).</summary>
    public int Height => _root == NullNode ? -1 : _nodes[_root].Height;

    /// <summary>The fattening margin in metres.</summary>
    public float Margin => _margin;

    /// <summary>Adds a proxy for <paramref name="aabb"/> (stored fattened by the margin) and returns its id.</summary>
    public int CreateProxy(in Aabb aabb, int userData)
    {
        int id = AllocateNode();
        ref Node node = ref _nodes[id];
        node.Aabb = aabb.Expand(_margin);
        node.UserData = userData;
        node.Height = 0;
        node.Moved = true;
        InsertLeaf(id);
        ++_proxyCount;
        return id;
    }

    /// <summary>Removes a proxy; its id may be reused by a later <see cref="CreateProxy"/>.</summary>
    public void DestroyProxy(int proxyId)
    {
        CheckProxy(proxyId);
        RemoveLeaf(proxyId);
        FreeNode(proxyId);
        --_proxyCount;
    }

    /// <summary>
    /// Updates a proxy to a new tight <paramref name="aabb"/>. While it stays inside the fat AABB nothing changes and
    /// this returns false; otherwise the proxy is re-inserted with a fresh fat AABB, extended along
    /// <paramref name="displacement"/> (the expected motion until the next update), and this returns true.
    /// </summary>
    public bool MoveProxy(int proxyId, in Aabb aabb, Vector3 displacement)
    {
        CheckProxy(proxyId);
        ref Node node = ref _nodes[proxyId];
        if (node.Aabb.Contains(aabb))
        {
            // Keep the fat box unless it is much larger than needed (e.g. the proxy slowed down).
            Aabb huge = aabb.Expand(4f * _margin + DisplacementMultiplier * displacement.Length());
            if (huge.Contains(node.Aabb))
            {
                return false;
            }
        }

        RemoveLeaf(proxyId);
        Aabb fat = aabb.Expand(_margin);
        Vector3 d = DisplacementMultiplier * displacement;
        fat.Min += Vector3.Min(d, Vector3.Zero);
        fat.Max += Vector3.Max(d, Vector3.Zero);
        node = ref _nodes[proxyId];
        node.Aabb = fat;
        node.Moved = true;
        InsertLeaf(proxyId);
        return true;
    }

    /// <summary>The proxy's fat AABB.</summary>
    public ref readonly Aabb GetFatAabb(int proxyId)
    {
        CheckProxy(proxyId);
        return ref _nodes[proxyId].Aabb;
    }

    /// <summary>The user data given at creation.</summary>
    public int GetUserData(int proxyId)
    {
        CheckProxy(proxyId);
        return _nodes[proxyId].UserData;
    }

    /// <summary>True when the proxy was created or re-inserted since the last <see cref="ClearMoved"/>.</summary>
    public bool WasMoved(int proxyId)
    {
        CheckProxy(proxyId);
        return _nodes[proxyId].Moved;
    }

    /// <summary>Clears the moved flag (after pairs for the proxy have been found).</summary>
    public void ClearMoved(int proxyId)
    {
        CheckProxy(proxyId);
        _nodes[proxyId].Moved = false;
    }

    /// <summary>
    /// Calls <paramref name="callback"/> for every proxy whose fat AABB overlaps <paramref name="box"/>, until it
    /// returns false. Allocation free: the traversal stack lives on the call stack (a heap array only if the tree is
    /// deeper than 256, which balancing rules out in practice).
    /// </summary>
    public void Query<T>(in Aabb box, ref T callback) where T : struct, ITreeQueryCallback
    {
        if (_root == NullNode)
        {
            return;
        }

        Span<int> stack = stackalloc int[StackCapacity];
        int count = 0;
        stack[count++] = _root;
        Node[] nodes = _nodes;
        while (count > 0)
        {
            int id = stack[--count];
            ref readonly Node node = ref nodes[id];
            if (!node.Aabb.Overlaps(box))
            {
                continue;
            }

            if (node.IsLeaf)
            {
                if (!callback.QueryCallback(id, node.UserData))
                {
                    return;
                }

                continue;
            }

            if (count + 2 > stack.Length)
            {
                Span<int> bigger = new int[stack.Length * 2];
                stack.CopyTo(bigger);
                stack = bigger;
            }

            stack[count++] = node.Child1;
            stack[count++] = node.Child2;
        }
    }

    /// <summary>Checks every structural invariant (links, heights, AVL balance, containment, free list); throws on violation.</summary>
    public void CheckInvariants()
    {
        if (_root != NullNode && _nodes[_root].Parent != NullNode)
        {
            throw new InvalidOperationException("root has a parent");
        }

        int leaves = _root == NullNode ? 0 : CheckSubtree(_root);
        if (leaves != _proxyCount)
        {
            throw new InvalidOperationException($"{leaves} leaves but {_proxyCount} proxies");
        }

        int free = 0;
        for (int i = _freeList; i != NullNode; i = _nodes[i].Parent)
        {
            if (_nodes[i].Height != -1)
            {
                throw new InvalidOperationException($"free node {i} is live");
            }

            ++free;
        }

        int live = _root == NullNode ? 0 : 2 * _proxyCount - 1;
        if (free + live != _nodes.Length)
        {
            throw new InvalidOperationException($"{free} free + {live} live != capacity {_nodes.Length}");
        }
    }

    private int CheckSubtree(int id)
    {
        ref Node node = ref _nodes[id];
        if (node.IsLeaf)
        {
            if (node.Height != 0 || node.Child2 != NullNode)
            {
                throw new InvalidOperationException($"leaf {id} malformed");
            }

            return 1;
        }

        ref Node c1 = ref _nodes[node.Child1];
        ref Node c2 = ref _nodes[node.Child2];
        if (c1.Parent != id || c2.Parent != id)
        {
            throw new InvalidOperationException($"children of {id} have wrong parent");
        }

        if (node.Height != 1 + Math.Max(c1.Height, c2.Height) || Math.Abs(c1.Height - c2.Height) > 1)
        {
            throw new InvalidOperationException($"node {id} height or balance wrong");
        }

        Aabb union = Aabb.Union(c1.Aabb, c2.Aabb);
        if (union.Min != node.Aabb.Min || union.Max != node.Aabb.Max)
        {
            throw new InvalidOperationException($"node {id} AABB is not the union of its children");
        }

        return CheckSubtree(node.Child1) + CheckSubtree(node.Child2);
    }

    private void CheckProxy(int proxyId)
    {
        if ((uint)proxyId >= (uint)_nodes.Length || _nodes[proxyId].Height != 0)
        {
            throw new ArgumentOutOfRangeException(nameof(proxyId), proxyId, "proxyId must be a live proxy of this tree.");
        }
    }

    private void LinkFreeNodes(int first)
    {
        for (int i = first; i < _nodes.Length; ++i)
        {
            _nodes[i].Parent = i + 1 < _nodes.Length ? i + 1 : NullNode;
            _nodes[i].Height = -1;
        }

        _freeList = first;
    }

    private int AllocateNode()
    {
        if (_freeList == NullNode)
        {
            // Growth is the only allocation; steady-state create/destroy reuses nodes.
            int old = _nodes.Length;
            Array.Resize(ref _nodes, old * 2);
            LinkFreeNodes(old);
        }

        int id = _freeList;
        ref Node node = ref _nodes[id];
        _freeList = node.Parent;
        node.Parent = NullNode;
        node.Child1 = NullNode;
        node.Child2 = NullNode;
        node.Height = 0;
        node.UserData = 0;
        node.Moved = false;
        ++_nodeCount;
        return id;
    }

    private void FreeNode(int id)
    {
        _nodes[id].Parent = _freeList;
        _nodes[id].Height = -1;
        _freeList = id;
        --_nodeCount;
    }

    private void InsertLeaf(int leaf)
    {
        if (_root == NullNode)
        {
            _root = leaf;
            _nodes[leaf].Parent = NullNode;
            return;
        }

        // Descend to the sibling that minimises the added surface area (the cost of a new parent there plus the
        // growth inherited by every ancestor).
        Aabb leafBox = _nodes[leaf].Aabb;
        int index = _root;
        while (!_nodes[index].IsLeaf)
        {
            ref Node node = ref _nodes[index];
            float area = node.Aabb.SurfaceArea;
            float combinedArea = Aabb.Union(node.Aabb, leafBox).SurfaceArea;
            float cost = 2f * combinedArea;
            float inheritance = 2f * (combinedArea - area);
            float cost1 = DescendCost(node.Child1, leafBox) + inheritance;
            float cost2 = DescendCost(node.Child2, leafBox) + inheritance;
            if (cost < cost1 && cost < cost2)
            {
                break;
            }

            index = cost1 < cost2 ? node.Child1 : node.Child2;
        }

        int sibling = index;
        int oldParent = _nodes[sibling].Parent;
        int newParent = AllocateNode();
        ref Node parent = ref _nodes[newParent];
        parent.Parent = oldParent;
        parent.Aabb = Aabb.Union(leafBox, _nodes[sibling].Aabb);
        parent.Height = _nodes[sibling].Height + 1;
        parent.Child1 = sibling;
        parent.Child2 = leaf;
        _nodes[sibling].Parent = newParent;
        _nodes[leaf].Parent = newParent;
        if (oldParent == NullNode)
        {
            _root = newParent;
        }
        else if (_nodes[oldParent].Child1 == sibling)
        {
            _nodes[oldParent].Child1 = newParent;
        }
        else
        {
            _nodes[oldParent].Child2 = newParent;
        }

        Refit(_nodes[leaf].Parent);
    }

    private float DescendCost(int child, in Aabb leafBox)
    {
        ref Node c = ref _nodes[child];
        float combined = Aabb.Union(c.Aabb, leafBox).SurfaceArea;
        return c.IsLeaf ? combined : combined - c.Aabb.SurfaceArea;
    }

    private void RemoveLeaf(int leaf)
    {
        if (leaf == _root)
        {
            _root = NullNode;
            return;
        }

        int parent = _nodes[leaf].Parent;
        int grandParent = _nodes[parent].Parent;
        int sibling = _nodes[parent].Child1 == leaf ? _nodes[parent].Child2 : _nodes[parent].Child1;
        if (grandParent == NullNode)
        {
            _root = sibling;
            _nodes[sibling].Parent = NullNode;
            FreeNode(parent);
            return;
        }

        if (_nodes[grandParent].Child1 == parent)
        {
            _nodes[grandParent].Child1 = sibling;
        }
        else
        {
            _nodes[grandParent].Child2 = sibling;
        }

        _nodes[sibling].Parent = grandParent;
        FreeNode(parent);
        Refit(grandParent);
    }

    // Walks to the root restoring balance, heights and AABBs.
    private void Refit(int index)
    {
        while (index != NullNode)
        {
            index = Balance(index);
            ref Node node = ref _nodes[index];
            ref Node c1 = ref _nodes[node.Child1];
            ref Node c2 = ref _nodes[node.Child2];
            node.Height = 1 + Math.Max(c1.Height, c2.Height);
            node.Aabb = Aabb.Union(c1.Aabb, c2.Aabb);
            index = node.Parent;
        }
    }

    // If node a's subtrees differ in height by more than one, rotates the taller child up and returns it (now in
    // a's place); otherwise returns a.
    private int Balance(int iA)
    {
        ref Node a = ref _nodes[iA];
        if (a.IsLeaf || a.Height < 2)
        {
            return iA;
        }

        int iB = a.Child1, iC = a.Child2;
        int balance = _nodes[iC].Height - _nodes[iB].Height;
        if (balance > 1)
        {
            return RotateUp(iA, iC, iB, childIsSecond: true);
        }

        if (balance < -1)
        {
            return RotateUp(iA, iB, iC, childIsSecond: false);
        }

        return iA;
    }

    // Lifts child iUp of iA above it. iUp's taller child stays under iUp; its shorter child moves under iA in
    // iUp's old slot, beside iOther.
    private int RotateUp(int iA, int iUp, int iOther, bool childIsSecond)
    {
        ref Node a = ref _nodes[iA];
        ref Node up = ref _nodes[iUp];
        int iF = up.Child1, iG = up.Child2;
        ref Node f = ref _nodes[iF];
        ref Node g = ref _nodes[iG];

        up.Child1 = iA;
        up.Parent = a.Parent;
        a.Parent = iUp;
        if (up.Parent == NullNode)
        {
            _root = iUp;
        }
        else if (_nodes[up.Parent].Child1 == iA)
        {
            _nodes[up.Parent].Child1 = iUp;
        }
        else
        {
            _nodes[up.Parent].Child2 = iUp;
        }

        int iKeep, iMove;
        if (f.Height > g.Height)
        {
            iKeep = iF;
            iMove = iG;
        }
        else
        {
            iKeep = iG;
            iMove = iF;
        }

        up.Child2 = iKeep;
        if (childIsSecond)
        {
            a.Child2 = iMove;
        }
        else
        {
            a.Child1 = iMove;
        }

        ref Node move = ref _nodes[iMove];
        ref Node keep = ref _nodes[iKeep];
        ref Node other = ref _nodes[iOther];
        move.Parent = iA;
        a.Aabb = Aabb.Union(other.Aabb, move.Aabb);
        a.Height = 1 + Math.Max(other.Height, move.Height);
        up.Aabb = Aabb.Union(a.Aabb, keep.Aabb);
        up.Height = 1 + Math.Max(a.Height, keep.Height);
        return iUp;
    }
}
