// Template for docs/integration.md's bulk export: what the snippet uses but does not show (usings, a world with a few
// bodies stepped by a FixedStepper, the buffer's capacity, the game's instanced draw call). The template then checks
// that the snippet drew every body's matrix, the one GetPose gives at the render time.
using System;
using System.Numerics;
using CartoonSim;
using CartoonSim.Colliders;

var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0, -9.81f, 0) });
world.AddCollider(ColliderDef.Floor());
for (int k = 0; k < 20; k++)
{
    world.CreateBody(new BodyDef { Position = new Vector3(k, 2 + k % 3, 0), Style = CartoonStyle.Figure1 });
}

var stepper = new FixedStepper(world);
stepper.Advance(0.1);
int capacity = 32;
string mesh = "ball";
int drawn = 0;
// <snippet />
if (drawn != world.BodyCount)
{
    throw new InvalidOperationException($"drew {drawn} of {world.BodyCount} bodies");
}

void DrawInstanced(string m, ReadOnlySpan<Matrix4x4> models)
{
    int k = 0;
    foreach (BodyId id in world.Bodies)
    {
        if (models[k++] != world.GetPose(id, stepper.RenderTime()).Matrix)
        {
            throw new InvalidOperationException($"instance {k - 1} is not {id}'s pose at the render time");
        }
    }

    drawn = models.Length;
}
