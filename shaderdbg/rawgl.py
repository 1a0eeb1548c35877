"""The few GL entry points moderngl does not expose (a shader compiled alone), through EGL on the current context."""

from __future__ import annotations

from .errors import NoContext

_SHADER_KINDS = {"vertex": 0x8B31, "fragment": 0x8B30}     # GL_VERTEX_SHADER, GL_FRAGMENT_SHADER


class _RawGL:
    """The few GL entry points moderngl does not expose (a lone compile), through EGL's
    ``eglGetProcAddress`` on the current context (the one ``context`` made)."""

    def __init__(self):
        import ctypes
        egl = ctypes.CDLL("libEGL.so.1")
        egl.eglGetProcAddress.restype = ctypes.c_void_p
        egl.eglGetProcAddress.argtypes = [ctypes.c_char_p]
        c = ctypes

        def fn(name, restype, *args):
            address = egl.eglGetProcAddress(name.encode())
            if not address:
                raise NoContext(f"the driver has no {name}")
            return c.CFUNCTYPE(restype, *args)(address)
        self._c = c
        self.create = fn("glCreateShader", c.c_uint, c.c_uint)
        self.source = fn("glShaderSource", None, c.c_uint, c.c_int, c.POINTER(c.c_char_p), c.POINTER(c.c_int))
        self.compile_ = fn("glCompileShader", None, c.c_uint)
        self.getiv = fn("glGetShaderiv", None, c.c_uint, c.c_uint, c.POINTER(c.c_int))
        self.log = fn("glGetShaderInfoLog", None, c.c_uint, c.c_int, c.POINTER(c.c_int), c.c_char_p)
        self.delete = fn("glDeleteShader", None, c.c_uint)

    def compile(self, kind: int, source: str) -> tuple[bool, str]:
        c = self._c
        shader = self.create(kind)
        try:
            text = source.encode()
            self.source(shader, 1, (c.c_char_p * 1)(text), (c.c_int * 1)(len(text)))
            self.compile_(shader)
            ok, size = c.c_int(), c.c_int()
            self.getiv(shader, 0x8B81, c.byref(ok))        # GL_COMPILE_STATUS
            self.getiv(shader, 0x8B84, c.byref(size))      # GL_INFO_LOG_LENGTH
            buf = c.create_string_buffer(max(size.value, 1))
            self.log(shader, len(buf), None, buf)
            return bool(ok.value), buf.value.decode(errors="replace")
        finally:
            self.delete(shader)


_raw_gl: _RawGL | None = None


def _gl() -> _RawGL:
    global _raw_gl
    if _raw_gl is None:
        _raw_gl = _RawGL()
    return _raw_gl


def compile_alone(stage: str, source: str) -> tuple[bool, str]:
    """Compile one stage's GLSL on the current context, without linking.

    Args:
        stage: "vertex" or "fragment".
        source: the complete text.

    Returns:
        (whether it compiled, the driver's log).
    """
    return _gl().compile(_SHADER_KINDS[stage], source)
