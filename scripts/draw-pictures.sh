#!/usr/bin/env bash
# Draws every picture of docs/images (or of the folder given as the first argument) headlessly: the demo's figures
# (the paper's figures, Breakout, the style parameters, the plots) and the MonoGame sample's screenshot.
# tests/CartoonSim.Docs.Tests/PictureTests.cs runs each command below with the folder in a temporary directory and
# fails when a committed picture differs from what they draw, or when a picture of docs/images is drawn by none.
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-docs/images}"
dotnet run --project samples/CartoonSim.Demo -- figures --out "$out"
SDL_VIDEODRIVER=offscreen dotnet run --project samples/CartoonSim.MonoGameSample -- --seconds 0.78 --screenshot "$out/monogame-sample.png"
