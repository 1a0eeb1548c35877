#!/usr/bin/env bash
# Gradescope runs this once, as root, when it builds the autograder's image (Ubuntu).
# The autograder's zip holds: setup.sh, run_autograder, rubric.toml, and shaderdbg's source as shaderdbg/.
set -euo pipefail
apt-get update
# Python, and Mesa's EGL with its software rasterizer (llvmpipe): an OpenGL 3.3 context without a GPU
apt-get install -y --no-install-recommends python3 python3-venv libegl1 libgl1-mesa-dri
python3 -m venv /opt/shaderdbg
/opt/shaderdbg/bin/pip install --quiet /autograder/source/shaderdbg
/opt/shaderdbg/bin/shaderdbg check diffuse >/dev/null    # the context works, and Mesa's shader cache is warm
