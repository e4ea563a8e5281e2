#!/usr/bin/env bash
# Quick start, command 1, exactly as README.md gives it (a test checks that the two agree).
set -euo pipefail
pip install -e ".[test]" && tetherdyn run osu_sphere_test5 --duration "40 s" -o out/sphere.nc --csv out/sphere.csv --force && tetherdyn plot out/sphere.nc -o out/
