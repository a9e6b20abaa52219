// Template for the snapshot snippets of docs/integration.md and docs/snapshot-format.md: what they use but do not
// show (usings, a world in the middle of its motion). The template then checks that the world the snippet restored
// is in the state it was saved in, and that it continues like a world that was never saved.
using System;
using System.Numerics;
using CartoonSim;
using CartoonSim.Colliders;

var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0, -9.81f, 0) });
world.AddCollider(ColliderDef.Floor());
BodyId ball = world.CreateBody(new BodyDef { Position = new Vector3(0, 2, 0), Style = CartoonStyle.Figure1 });
for (int k = 0; k < 40; k++)
{
    world.Step(1f / 60f);
}

ulong saved = world.ComputeStateHash();
// <snippet />
if (world.ComputeStateHash() != saved)
{
    throw new InvalidOperationException("the restored world is not in the state it was saved in");
}

var twin = CartoonWorld.FromSnapshot(buffer, 1);
world.Step(1f / 60f);
twin.Step(1f / 60f);
if (world.ComputeStateHash() != twin.ComputeStateHash() || world.GetPose(ball).Center != twin.GetPose(ball).Center)
{
    throw new InvalidOperationException("a world made from the snapshot does not continue like the original");
}
