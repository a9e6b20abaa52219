// Template for docs/integration.md's game loop: what the snippet uses but does not show (usings, the frame's length,
// the game's meshes and its Draw call). The snippet creates the world itself; the template then checks that the
// loop drew every body once per frame.
using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim;
using CartoonSim.Colliders;

float deltaSeconds = 1f / 60f;                       // the frame's length, from the game's clock
var meshOf = new Meshes();                           // the game's mesh of each body
int draws = 0;
for (int frame = 0; frame < 3; frame++)
{
// <snippet />
}

if (draws != 3)
{
    throw new InvalidOperationException($"the loop drew {draws} times in 3 frames of one body");
}

void Draw(string mesh, Matrix4x4 model) => draws += model.M44 == 1f && mesh.Length > 0 ? 1 : 0;   // the game's renderer

sealed class Meshes
{
    public string this[BodyId id] => id == default ? "" : "ball";
}
