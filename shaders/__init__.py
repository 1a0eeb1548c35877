"""The bundled lab shaders (installed as the package shaderdbg.shaders)."""
