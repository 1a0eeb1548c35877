"""decode: framebuffer bytes in, numbers out — the encodings (each owning its GLSL and numpy halves) and the Frame."""

from .encodings import ENCODINGS, Encoding, Flag, encoding
from .frame import CAPTURED_BIT, FLAGGED_BIT, Frame, decode_frame

__all__ = ["ENCODINGS", "Encoding", "Flag", "encoding", "Frame", "decode_frame", "CAPTURED_BIT", "FLAGGED_BIT"]
