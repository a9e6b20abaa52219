using System;
using Microsoft.Xna.Framework;

namespace CartoonSim.MonoGame;

/// <summary>
/// A <see cref="GameComponent"/> that steps a <see cref="CartoonWorld"/> at a fixed rate in <c>Update</c> and then
/// interpolates <see cref="Bodies"/> for drawing. Add it to <c>Game.Components</c>; draw with <see cref="CartoonBodies.GetWorldMatrix(BodyId)"/>.
/// </summary>
public class CartoonWorldComponent : GameComponent
{
    /// <summary>Creates the component for <paramref name="world"/>, stepping every <paramref name="stepSeconds"/>.</summary>
    public CartoonWorldComponent(Game game, CartoonWorld world, float stepSeconds = 1f / 60f, int maxStepsPerUpdate = 8)
        : base(game)
    {
        Stepper = new FixedStepper(world, stepSeconds, maxStepsPerUpdate);
        Bodies = new CartoonBodies(world);
    }

    /// <summary>The world being stepped.</summary>
    public CartoonWorld World => Stepper.World;

    /// <summary>The fixed-step accumulator (its <see cref="FixedStepper.Stepped"/> callback sees every step's events).</summary>
    public FixedStepper Stepper { get; }

    /// <summary>The bodies whose world matrices are interpolated after each update.</summary>
    public CartoonBodies Bodies { get; }

    /// <summary>Steps the world by the frame's elapsed game time and interpolates the tracked bodies.</summary>
    public override void Update(GameTime gameTime)
    {
        ArgumentNullException.ThrowIfNull(gameTime);
        Stepper.Advance(gameTime.ElapsedGameTime.TotalSeconds);
        Bodies.Interpolate(Stepper.Alpha);
        base.Update(gameTime);
    }
}
