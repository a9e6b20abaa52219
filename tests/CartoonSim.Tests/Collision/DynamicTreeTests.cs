using System;
using System.Collections.Generic;
using System.Linq;
using System.Numerics;
using CartoonSim.Collision;
using CartoonSim.Geometry;
using NUnit.Framework;

namespace CartoonSim.Tests.Collision;

[TestFixture]
public sealed class DynamicTreeTests
{
    private struct Collect : ITreeQueryCallback
    {
        public List<int> Found;
        public bool QueryCallback(int proxyId, int userData)
        {
            Found.Add(userData);
            return true;
        }
    }

    private struct StopAfter : ITreeQueryCallback
    {
        public int Remaining, Calls;
        public bool QueryCallback(int proxyId, int userData)
        {
            ++Calls;
            return --Remaining > 0;
        }
    }

    private static Aabb RandomBox(Random rng, float world)
    {
        var c = new Vector3(rng.NextSingle(), rng.NextSingle(), rng.NextSingle()) * world;
        var h = new Vector3(rng.NextSingle(), rng.NextSingle(), rng.NextSingle()) * 2f + new Vector3(0.01f);
        return new Aabb(c - h, c + h);
    }

    [Test]
    public void Query_AgreesExactlyWithBruteForce_OverRandomInsertMoveRemoveSequences()
    {
        var rng = new Random(2024);
        var tree = new DynamicTree(margin: 0.1f, capacity: 4);
        var live = new Dictionary<int, int>(); // user data -> proxy id
        int nextUser = 0;
        int reinserted = 0, kept = 0;
        for (int step = 0; step < 6000; ++step)
        {
            int op = rng.Next(10);
            if (op < 4 || live.Count < 5)
            {
                live[nextUser] = tree.CreateProxy(RandomBox(rng, 60f), nextUser);
                ++nextUser;
            }
            else if (op < 6)
            {
                int user = live.Keys.ElementAt(rng.Next(live.Count));
                tree.DestroyProxy(live[user]);
                live.Remove(user);
            }
            else
            {
                int user = live.Keys.ElementAt(rng.Next(live.Count));
                int id = live[user];
                Aabb fat = tree.GetFatAabb(id);
                Vector3 move = RandomGeometry.InBall(rng, rng.Next(3) == 0 ? 5f : 0.05f);
                var tight = new Aabb(fat.Min + new Vector3(tree.Margin) + move, fat.Max - new Vector3(tree.Margin) + move);
                if (!tight.IsValid) tight = new Aabb(tight.Center, tight.Center);
                bool moved = tree.MoveProxy(id, tight, move);
                if (moved) ++reinserted; else ++kept;
                Assert.That(tree.GetFatAabb(id).Contains(tight), Is.True, "fat AABB must contain the tight one");
                if (moved) Assert.That(tree.WasMoved(id), Is.True, "re-inserted proxy must be flagged moved");
                tree.ClearMoved(id);
            }

            if (step % 50 == 0)
            {
                tree.CheckInvariants();
                Aabb query = RandomBox(rng, 60f).Expand(rng.NextSingle() * 10f);
                var expected = live.Where(kv => tree.GetFatAabb(kv.Value).Overlaps(query)).Select(kv => kv.Key).OrderBy(k => k).ToList();
                var collect = new Collect { Found = new List<int>() };
                tree.Query(query, ref collect);
                Assert.That(collect.Found.OrderBy(k => k).ToList(), Is.EqualTo(expected), $"step {step}");
                Assert.That(tree.ProxyCount, Is.EqualTo(live.Count));
            }
        }

        // An AVL-balanced tree of n leaves is at most ~1.44 log2(n) + 2 high.
        Assert.That(tree.Height, Is.LessThanOrEqualTo((int)(1.45 * Math.Log2(tree.ProxyCount)) + 2));
        Assert.That(reinserted, Is.GreaterThan(100));
        Assert.That(kept, Is.GreaterThan(100));
    }

    [Test]
    public void Query_StopsImmediately_WhenCallbackReturnsFalse()
    {
        var tree = new DynamicTree();
        for (int i = 0; i < 50; ++i) tree.CreateProxy(new Aabb(Vector3.Zero, Vector3.One), i);
        var stop = new StopAfter { Remaining = 3 };

        tree.Query(new Aabb(Vector3.Zero, Vector3.One), ref stop);

        Assert.That(stop.Calls, Is.EqualTo(3));
    }

    [Test]
    public void MoveProxy_ReturnsFalseAndKeepsFatBox_WhenMotionStaysInsideMargin()
    {
        var tree = new DynamicTree(margin: 0.5f);
        int id = tree.CreateProxy(new Aabb(Vector3.Zero, Vector3.One), 7);
        Aabb before = tree.GetFatAabb(id);

        bool moved = tree.MoveProxy(id, new Aabb(new Vector3(0.2f), new Vector3(1.2f)), new Vector3(0.2f));

        Assert.That(moved, Is.False);
        Assert.That(tree.GetFatAabb(id).Min, Is.EqualTo(before.Min));
        Assert.That(tree.GetUserData(id), Is.EqualTo(7));
    }

    [Test]
    public void MoveProxy_ExtendsFatBoxAlongDisplacement_WhenReinserted()
    {
        var tree = new DynamicTree(margin: 0.1f);
        int id = tree.CreateProxy(new Aabb(Vector3.Zero, Vector3.One), 0);

        bool moved = tree.MoveProxy(id, new Aabb(new Vector3(3, 0, 0), new Vector3(4, 1, 1)), new Vector3(3, 0, 0));

        Assert.That(moved, Is.True);
        Aabb fat = tree.GetFatAabb(id);
        Assert.That(fat.Max.X, Is.EqualTo(4f + 0.1f + DynamicTree.DisplacementMultiplier * 3f).Within(1e-5f));
        Assert.That(fat.Min.X, Is.EqualTo(3f - 0.1f).Within(1e-5f));
    }

    [Test]
    public void DestroyProxy_Throws_WhenIdIsNotLive()
    {
        var tree = new DynamicTree();
        int id = tree.CreateProxy(new Aabb(Vector3.Zero, Vector3.One), 0);
        tree.DestroyProxy(id);

        Assert.That(() => tree.DestroyProxy(id), Throws.TypeOf<ArgumentOutOfRangeException>());
        Assert.That(() => tree.GetFatAabb(12345), Throws.TypeOf<ArgumentOutOfRangeException>());
    }
}
