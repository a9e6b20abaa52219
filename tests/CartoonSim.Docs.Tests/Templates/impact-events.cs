// Template for docs/integration.md's event loop: a ball falls on a block (a box collider); each frame the snippet reads
// the step's events. The template then checks what the doc promises: the block an impact names is removed and scored.
using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim;
using CartoonSim.Colliders;

var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0, -9.81f, 0) });
var blocks = new HashSet<ColliderId> { world.AddCollider(ColliderDef.Box(new Vector3(0, 0.5f, 0), new Vector3(1, 0.5f, 1), Quaternion.Identity)) };
world.AddCollider(ColliderDef.Floor(-1f));
world.CreateBody(new BodyDef { Position = new Vector3(0, 4, 0), Style = CartoonStyle.Figure1 });
int score = 0, sounds = 0;
for (int frame = 0; frame < 120 && score == 0; frame++)
{
    world.Step(1f / 60f);
// <snippet />
}

ColliderId block = new List<ColliderId>(blocks)[0];
if (score != 10 || world.IsValid(block) || sounds != 1)
{
    throw new InvalidOperationException($"score {score}, block still there: {world.IsValid(block)}, sounds {sounds}");
}

void PlaySound(string name, float volume) => sounds += volume is > 0f and <= 1f && name.Length > 0 ? 1 : 0;   // the game's audio
