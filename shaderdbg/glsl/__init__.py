"""GLSL halves of the capture runtime and the encodings (loaded by shaderdbg.resources)."""
