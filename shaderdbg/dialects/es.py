"""GLSL ES 1.00 (WebGL 1) and 3.x (WebGL 2) as desktop GLSL: the version, the ES-only extensions and their names."""

from __future__ import annotations

import re

from .model import Dialect, Fault
from .tree import Edits, line, nodes

#: the desktop version each GLSL ES 3.x is compiled as (the functions ES 3.00 has beyond 3.30, the
#: pack/unpack family, need 4.20; llvmpipe has it, softpipe stops at 3.30)
DESKTOP = {300: 330, 310: 430, 320: 450}
PACKING = {"packSnorm2x16", "unpackSnorm2x16", "packUnorm2x16", "unpackUnorm2x16",
           "packHalf2x16", "unpackHalf2x16"}
#: ES extensions whose features desktop GLSL has built in: the directive is dropped
BUILT_IN = {"GL_OES_standard_derivatives", "GL_EXT_shader_texture_lod", "GL_EXT_frag_depth",
            "GL_EXT_draw_buffers", "GL_OES_texture_3D", "GL_EXT_shadow_samplers", "GL_OES_EGL_image_external",
            "GL_OES_EGL_image_external_essl3", "GL_EXT_texture_array", "GL_OES_sample_variables",
            "GL_OES_shader_multisample_interpolation", "GL_EXT_shader_io_blocks", "GL_OES_shader_io_blocks",
            "GL_EXT_gpu_shader5", "GL_OES_gpu_shader5", "GL_EXT_texture_buffer", "GL_OES_texture_buffer",
            "GL_EXT_geometry_shader", "GL_OES_geometry_shader", "GL_EXT_clip_cull_distance"}
#: what desktop GLSL cannot do at all
UNSUPPORTED = {"GL_EXT_shader_framebuffer_fetch": "reads the framebuffer (gl_LastFragData)",
               "GL_ARM_shader_framebuffer_fetch": "reads the framebuffer (gl_LastFragColorARM)",
               "GL_OVR_multiview": "renders several views at once (multiview)",
               "GL_OVR_multiview2": "renders several views at once (multiview)"}
#: ES 1.00 extension names -> the GLSL 1.x (legacy) or core names
RENAMED = {"texture2DLodEXT": "texture2DLod", "texture2DProjLodEXT": "texture2DProjLod",
           "textureCubeLodEXT": "textureCubeLod", "texture2DGradEXT": "textureGrad",
           "texture2DProjGradEXT": "textureProjGrad", "textureCubeGradEXT": "textureGrad",
           "shadow2DEXT": "shadow2D", "shadow2DProjEXT": "shadow2DProj", "gl_FragDepthEXT": "gl_FragDepth",
           "samplerExternalOES": "sampler2D", "texture3DLodOES": "texture3DLod"}


def translate(source: str, info, root, stage: str, specialize: dict) -> Dialect | None:
    """A ``#version 100`` or ``#version 3x0 es`` shader's desktop source; None for any other."""
    es3 = info.version_profile == "es" and info.version in DESKTOP
    if info.version != 100 and not es3:
        return None
    e = Edits(source)
    extensions(e, root)
    gl_es(e, root)
    for node in nodes(root):
        name = e.text(node) if node.child_count == 0 else ""
        if name in RENAMED:
            e.replace(node, RENAMED[name], name, RENAMED[name])
    if not es3:
        return Dialect("es1", "GLSL ES 1.00", e.applied(), source, stage, 330, changes=e.summary(), legacy=True)
    desktop = DESKTOP[info.version]
    calls = {e.text(n.child_by_field_name("function")) for n in nodes(root) if n.type == "function_call"
             and n.child_by_field_name("function") is not None}
    if desktop < 420 and calls & PACKING:
        desktop = 420
    version = next(n for n in root.children if n.type == "preproc_version")
    e.replace(version, f"#version {desktop} core", e.text(version).strip(), f"#version {desktop} core")
    return Dialect("es3", f"GLSL ES {info.version // 100}.{info.version % 100:02d}", e.applied(), source, stage,
                   desktop, changes=e.summary())


def extensions(e: Edits, root) -> None:
    """Drop the directives of ES extensions desktop GLSL has built in; refuse those it cannot do."""
    for node in nodes(root):
        if node.type != "preproc_extension":
            continue
        arg = next((c for c in node.children if c.type == "preproc_arg"), None)
        ext = e.text(arg).split(":")[0].strip() if arg is not None else ""
        if ext in UNSUPPORTED:
            raise Fault(line(node), f"{ext} {UNSUPPORTED[ext]}, which OpenGL cannot do; shaderdbg cannot run "
                                    f"this shader.")
        if ext in BUILT_IN:
            e.replace(node, "", f"#extension {ext}", "dropped (built into desktop GLSL)")


def gl_es(e: Edits, root) -> None:
    """GLSL ES defines GL_ES (as 1) and desktop GLSL may not (the GL_ prefix is reserved): the
    conditions that test it are settled here, on their own lines (``#ifdef GL_ES`` -> ``#if 1``)."""
    for n in nodes(root):
        if n.type == "preproc_ifdef" and n.child_by_field_name("name") is not None \
                and e.text(n.child_by_field_name("name")) == "GL_ES":
            word = e.text(n.children[0])
            e.replace((n.start_byte, n.child_by_field_name("name").end_byte), "#if 1" if word == "#ifdef" else "#if 0",
                      f"{word} GL_ES", "#if 1 (GLSL ES defines GL_ES)" if word == "#ifdef" else "#if 0")
        elif n.type in ("preproc_if", "preproc_elif") and n.child_by_field_name("condition") is not None:
            cond = n.child_by_field_name("condition")
            text = e.text(cond)
            settled = re.sub(r"defined\s*\(\s*GL_ES\s*\)|defined\s+GL_ES\b|\bGL_ES\b", "1", text)
            if settled != text:
                e.replace(cond, settled, "GL_ES in #if", "1")
