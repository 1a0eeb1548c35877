"""scene: what the user gave (--set, --vary, --texture, scene files, meshes) in, the least scene that drives the shader out."""

from .file import load_scene, parse_scene
from .geometry import MESHES
from .spec import Scene, SceneSpec, resolve

__all__ = ["SceneSpec", "Scene", "resolve", "load_scene", "parse_scene", "MESHES"]
