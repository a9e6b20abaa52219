#!/usr/bin/env bash
# Draws every picture of docs/images (or of the folder given as the first argument) headlessly: the demo's figures
# (the paper's figures, Breakout, the style parameters, the plots), the MonoGame sample's screenshot and the Jitter2
# demo's strobes (docs/engines.md, docs/model.md).
# tests/CartoonSim.Docs.Tests/PictureTests.cs runs each command below with the folder in a temporary directory and
# fails when a committed picture differs from what they draw, or when a picture of docs/images is drawn by none.
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-docs/images}"
dotnet run --project samples/CartoonSim.Demo -- figures --out "$out"
SDL_VIDEODRIVER=offscreen dotnet run --project samples/CartoonSim.MonoGameSample -- --seconds 0.78 --screenshot "$out/monogame-sample.png"
dotnet run --project samples/CartoonSim.JitterDemo -- render --strobe --frames 240 --every 10 --size 900x540 --out "$out/jitter2-stairs-cartoon.png"
dotnet run --project samples/CartoonSim.JitterDemo -- render --strobe --rigid --frames 240 --every 10 --size 900x540 --out "$out/jitter2-stairs-rigid.png"
dotnet run --project samples/CartoonSim.JitterDemo -- render --drop --strobe --frames 200 --every 5 --size 1000x480 --out "$out/jitter2-drop-cartoon.png"
dotnet run --project samples/CartoonSim.JitterDemo -- render --drop --strobe --rigid --frames 200 --every 5 --size 1000x480 --out "$out/jitter2-drop-rigid.png"
