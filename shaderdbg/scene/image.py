"""Image files as textures: their real depth (8 or 16 bits), and the sizes a texture may have, checked before decoding."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..errors import BadValue

#: the widest and tallest texture read (Mesa's GL_MAX_TEXTURE_SIZE; the renderer checks its own driver's too)
MAX_TEXTURE_SIZE = 16384
#: the most pixels a texture may have (a 16-bit RGBA one of this size is 512 MiB)
MAX_TEXTURE_PIXELS = 8192 * 8192


def load_image(file) -> np.ndarray:
    """An image file as RGBA pixels (H, W, 4) with row 0 at the bottom, as GL stores textures:
    uint8, or uint16 for a 16-bit image (a 16-bit PNG keeps its 16 bits).

    Raises:
        BadValue: a missing, unreadable or unsupported file, or one larger than a texture may be
            (``MAX_TEXTURE_SIZE`` a side, ``MAX_TEXTURE_PIXELS`` in all), with the limit.
    """
    from PIL import Image, UnidentifiedImageError
    path = Path(file)
    try:
        if not path.is_file():
            what = "does not exist" if not path.exists() else "is not a regular file"
            raise BadValue(f"texture file '{file}' {what}.")
    except OSError as e:
        raise BadValue(f"cannot read texture '{file}': {e.strerror or e}") from None
    try:
        with _no_bomb_check(Image):
            im = Image.open(path)
        with im:
            w, h = im.size
            if w > MAX_TEXTURE_SIZE or h > MAX_TEXTURE_SIZE:
                raise BadValue(f"texture '{file}' is {w}x{h}: the driver holds at most "
                               f"{MAX_TEXTURE_SIZE}x{MAX_TEXTURE_SIZE} (GL_MAX_TEXTURE_SIZE).")
            if w * h > MAX_TEXTURE_PIXELS:
                raise BadValue(f"texture '{file}' is {w}x{h} ({w * h} pixels): shaderdbg reads at most "
                               f"{MAX_TEXTURE_PIXELS} pixels ({int(MAX_TEXTURE_PIXELS ** 0.5)}x"
                               f"{int(MAX_TEXTURE_PIXELS ** 0.5)}).")
            pixels = _pixels(im, path, file)
    except BadValue:
        raise
    except (OSError, UnidentifiedImageError, ValueError, SyntaxError, Image.DecompressionBombError) as e:
        raise BadValue(f"cannot read texture '{file}': {e}") from None
    return np.ascontiguousarray(pixels[::-1])


class _no_bomb_check:
    """Pillow's decompression-bomb check off while a file is opened (the size is checked here,
    with the limit in the message); its warning too."""

    def __init__(self, image_module):
        self.image = image_module

    def __enter__(self):
        import warnings
        self.saved = self.image.MAX_IMAGE_PIXELS
        self.image.MAX_IMAGE_PIXELS = None
        self.warnings = warnings.catch_warnings()
        self.warnings.__enter__()
        warnings.simplefilter("ignore", self.image.DecompressionBombWarning)

    def __exit__(self, *exc):
        self.image.MAX_IMAGE_PIXELS = self.saved
        self.warnings.__exit__(*exc)
        return False


def _pixels(im, path: Path, file) -> np.ndarray:
    """RGBA pixels, top row first: 8-bit images as uint8, 16-bit ones as uint16."""
    from PIL import Image
    if im.mode in ("I;16", "I;16B", "I;16L", "I"):         # 16-bit grey (Pillow keeps all 16 bits)
        grey = np.asarray(im).astype(np.int64)
        if grey.min() < 0 or grey.max() > 65535:
            raise BadValue(f"texture '{file}' holds integers beyond 16 bits; give an 8- or 16-bit image.")
        grey = grey.astype(np.uint16)
        return np.stack([grey, grey, grey, np.full_like(grey, 65535)], axis=-1)
    tile = im.tile[0] if im.format == "PNG" and len(im.tile) == 1 else None
    rawmode = tile.args if tile is not None and isinstance(tile.args, str) else None
    if rawmode is not None and rawmode.endswith(";16B"):
        # Pillow reads a 16-bit colour PNG's high bytes; the same decode unpacking the low bytes
        # (";16L" takes the other byte of each pair) gives the rest
        if rawmode not in ("RGB;16B", "RGBA;16B"):
            raise BadValue(f"texture '{file}': a 16-bit grey-and-alpha PNG is not read; save it as "
                           f"16-bit RGBA or grey.")
        high = np.asarray(im.convert("RGBA")).astype(np.uint16)
        with Image.open(path) as again:
            again.tile = [again.tile[0]._replace(args=rawmode.replace(";16B", ";16L"))]
            low = np.asarray(again.convert("RGBA")).astype(np.uint16)
        pixels = (high << 8) | low
        if rawmode == "RGB;16B":
            pixels[..., 3] = 65535
        return pixels
    return np.asarray(im.convert("RGBA"))
