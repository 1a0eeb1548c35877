"""check: a shader and its paper in, a verdict per named step over the probe scenes out (worker processes for many)."""
