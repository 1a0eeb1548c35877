"""Vulkan GLSL as OpenGL GLSL: descriptor sets, push constants, specialization constants, the vertex indices."""

from __future__ import annotations

from .model import Dialect, Fault, SpecConstant
from .tree import Edits, first_code, line, nodes

#: layout arguments only Vulkan has; set and push_constant are dropped, the rest are refused
VULKAN_LAYOUT = {"set", "push_constant", "constant_id", "input_attachment_index", "shaderRecordEXT",
                 "shaderRecordNV", "buffer_reference", "buffer_reference_align"}
RENAMED = {"gl_VertexIndex": "gl_VertexID", "gl_InstanceIndex": "gl_InstanceID"}
SUBPASS = ("subpassInput", "subpassInputMS", "isubpassInput", "isubpassInputMS", "usubpassInput",
           "usubpassInputMS")
#: Vulkan's separate image types -> the combined sampler OpenGL has
IMAGES = {f"{p}texture{d}": f"{p}sampler{d}" for p in ("", "i", "u")
          for d in ("1D", "2D", "3D", "Cube", "2DArray", "1DArray", "CubeArray", "2DMS", "2DMSArray", "Buffer")}
EXTENSIONS = {"GL_KHR_vulkan_glsl", "GL_EXT_nonuniform_qualifier", "GL_GOOGLE_cpp_style_line_directive",
              "GL_EXT_debug_printf"}
REFUSED = {"GL_EXT_buffer_reference": "buffer device addresses (buffer_reference)",
           "GL_EXT_buffer_reference2": "buffer device addresses (buffer_reference)",
           "GL_EXT_ray_tracing": "a ray-tracing stage", "GL_EXT_ray_query": "ray queries",
           "GL_EXT_mesh_shader": "a mesh-shader stage", "GL_NV_mesh_shader": "a mesh-shader stage",
           "GL_EXT_scalar_block_layout": "the scalar block layout",
           "GL_EXT_fragment_shader_barycentric": "reading the barycentric coordinates (gl_BaryCoordEXT)"}


def is_vulkan(e: Edits, root) -> bool:
    for n in nodes(root):
        if n.type == "layout_argument" and n.children and e.text(n.children[0]) in VULKAN_LAYOUT:
            return True
        if n.child_count == 0 and (e.text(n) in RENAMED or e.text(n) in SUBPASS):
            return True
        if n.type == "preproc_extension" and any(x in e.text(n) for x in EXTENSIONS | set(REFUSED)):
            return True
    return False


def translate(source: str, info, root, stage: str, specialize: dict) -> Dialect | None:
    """A Vulkan shader's OpenGL source (specialization constants at their defaults, or as in
    `specialize`); None for a shader with nothing only Vulkan has."""
    e = Edits(source)
    if not is_vulkan(e, root):
        return None
    for n in nodes(root):
        if n.type == "preproc_extension":
            ext = e.text(n).split()[1] if len(e.text(n).split()) > 1 else ""
            if ext in REFUSED:
                raise Fault(line(n), f"{ext}: {REFUSED[ext]} has no OpenGL counterpart; shaderdbg cannot run this "
                                     f"shader.")
            if ext in EXTENSIONS:
                e.replace(n, "", f"#extension {ext}", "dropped (Vulkan only)")
        elif n.type == "layout_qualifier":
            _layout(e, n)
        elif n.child_count == 0 and e.text(n) in SUBPASS:
            raise Fault(line(n), f"a subpass input ({e.text(n)}) reads the render pass's attachment at this "
                                 f"pixel, which OpenGL cannot express; to inspect the shader, declare it "
                                 f"'uniform sampler2D' and read it with texelFetch(…, ivec2(gl_FragCoord.xy), 0), "
                                 f"then give the attachment with --texture.")
        elif n.type == "function_call" and e.text(n).startswith("nonuniformEXT"):
            raise Fault(line(n), "nonuniformEXT indexes a bindless descriptor array, which shaderdbg cannot bind; "
                                 "declare the array with a size (or a single sampler) to inspect the shader.")
        elif n.type == "function_call" and e.text(n).startswith("debugPrintfEXT"):
            e.replace(n, "0", "debugPrintfEXT", "0 (OpenGL has no shader printf)")
        elif n.child_count == 0 and e.text(n) in RENAMED:
            e.replace(n, RENAMED[e.text(n)], e.text(n), RENAMED[e.text(n)])
        elif n.type == "declarator":
            _unsized(e, n)
    _separate_samplers(e, root)
    specs = spec_constants(source, root)
    for name, value in specialize.items():
        e.replace(specs[name].span, value, f"specialization constant {name}", f"{value} (--set)")
    hidden = ()
    reads_coord = any(n.type == "identifier" and e.text(n) == "gl_FragCoord" for n in nodes(root))
    if stage == "fragment" and reads_coord and info.first_declaration < len(e.data):
        at = first_code(root, e.data, info.first_declaration)
        e.replace((at, at), "layout(origin_upper_left) in vec4 gl_FragCoord; ", "gl_FragCoord",
                  "origin upper-left, as in Vulkan (redeclared)")
        hidden = ("gl_FragCoord",)
    version = info.version or 450
    return Dialect("vulkan", f"Vulkan GLSL {version}", e.applied(), source, stage, version, changes=e.summary(),
                   specs=specs, hidden=hidden)


def _layout(e: Edits, node) -> None:
    """Drop the layout arguments OpenGL does not know (the whole qualifier when none is left)."""
    args = [c for c in node.children if c.type == "layout_argument"]
    words = [e.text(a.children[0]) if a.children else "" for a in args]
    if "input_attachment_index" in words:
        raise Fault(line(node), "a subpass input (input_attachment_index) reads the render pass's attachment, "
                                "which OpenGL cannot express; declare it 'uniform sampler2D' and read it with "
                                "texelFetch to inspect the shader.")
    if any(w.startswith(("shaderRecord", "buffer_reference")) for w in words):
        raise Fault(line(node), f"layout({', '.join(words)}) has no OpenGL counterpart; shaderdbg cannot run "
                                f"this shader.")
    drop = {"set", "push_constant", "constant_id"} | ({"std430"} if "push_constant" in words else set())
    packing = _default_packing(e, node, words)
    if not any(w in drop for w in words) and not _in_push_block(e, node) and not packing:
        return
    if _in_push_block(e, node):
        drop |= {"offset"}
    keep = [e.text(a) for a, w in zip(args, words) if w not in drop] + packing
    what = ", ".join(w for w in words if w in drop)
    if packing and not what:
        e.replace(node, f"layout({', '.join(keep)})", f"layout({', '.join(words)})",
                  f"{packing[0]}, Vulkan's layout for the block")
        return
    e.replace(node, f"layout({', '.join(keep)})" if keep else "", f"layout({what})",
              "dropped (a plain uniform block)" if "push_constant" in words else "dropped")


def _default_packing(e: Edits, node, words: list[str]) -> list[str]:
    """``["std140"]`` for a uniform block's own qualifier, ``["std430"]`` for a storage block's, where
    it names no packing: those are Vulkan's layouts, and OpenGL's default (shared) refuses the members'
    ``layout(offset = …)``. Empty for anything else."""
    if "push_constant" in words or {"std140", "std430", "packed", "shared"} & set(words):
        return []
    decl = node.parent
    while decl is not None and decl.type not in ("declaration", "field_declaration", "translation_unit"):
        decl = decl.parent
    if decl is None or decl.type != "declaration" or not any(c.type == "field_declaration_list" for c in decl.children):
        return []
    head = e.text(decl).split("{", 1)[0].split()
    return ["std140"] if "uniform" in head else ["std430"] if "buffer" in head else []


def _in_push_block(e: Edits, node) -> bool:
    """Whether a layout qualifier is a member's, inside a push-constant block (``layout(offset = 16)``)."""
    up, member, top = node.parent, False, node
    while up is not None and up.type != "translation_unit":
        member = member or up.type == "field_declaration"
        top, up = up, up.parent
    return member and "push_constant" in e.text(top).split("{", 1)[0]


def _unsized(e: Edits, decl) -> None:
    """A global array of samplers or images without a size is a bindless descriptor array."""
    dims = [c for c in decl.children if c.type == "array_specifier"]
    if not dims or e.text(dims[0]).replace(" ", "") != "[]":
        return
    type_node = next((c for c in decl.children if c.type == "type"), None)
    kind = e.text(type_node) if type_node is not None else ""
    if "sampler" in kind or "texture" in kind or "image" in kind:
        raise Fault(line(decl), f"'{e.text(decl.child_by_field_name('name'))}[]' is a bindless descriptor array "
                                f"(no size), which OpenGL cannot bind; give it a size to inspect the shader.")


def _separate_samplers(e: Edits, root) -> None:
    """Vulkan's separate images and samplers (``uniform texture2D t; uniform sampler s;
    texture(sampler2D(t, s), uv)``) as OpenGL's combined samplers: t becomes a sampler2D, s goes."""
    images, samplers = set(), []
    for n in nodes(root):
        if n.type == "declaration" and n.parent is not None and n.parent.type == "translation_unit":
            spec = next((c for c in nodes(n) if c.type == "type_specifier"), None)
            word = e.text(spec) if spec is not None else ""
            names = [e.text(d.child_by_field_name("name")) for d in nodes(n) if d.type == "declarator"
                     and d.child_by_field_name("name") is not None]
            if word in IMAGES:
                e.replace(spec, IMAGES[word], word, IMAGES[word])
                images.update(names)
            elif word in ("sampler", "samplerShadow"):
                e.replace(n, "", f"uniform {word}", "dropped (the image it is combined with samples)")
                samplers += names
    if not images:
        return
    for n in nodes(root):
        if n.type == "function_call" and n.children and n.children[0].type == "type_specifier":
            args = next((c for c in n.children if c.type == "argument_list"), None)
            parts = [c for c in args.children if c.type not in (",", "(", ")")] if args is not None else []
            if len(parts) == 2 and _root(e.text(parts[0])) in images and _root(e.text(parts[1])) in samplers:
                e.replace(n, e.text(parts[0]), e.text(n), e.text(parts[0]))


def _root(text: str) -> str:
    """The array a subscript indexes (``textures[i]`` -> textures), or the name itself."""
    return text.split("[", 1)[0].strip()


def spec_constants(source: str, root) -> dict[str, SpecConstant]:
    """``layout(constant_id = N) const T NAME = V;`` of a source, by name (with the byte span of V)."""
    e = Edits(source)
    out = {}
    for n in nodes(root):
        if n.type != "layout_argument" or not n.children or e.text(n.children[0]) != "constant_id":
            continue
        decl = n.parent
        while decl is not None and decl.type != "declarator":
            decl = decl.parent
        if decl is None:
            continue
        value = decl.child_by_field_name("value")
        name = decl.child_by_field_name("name")
        spec = next((c for c in nodes(decl) if c.type == "type_specifier"), None)
        ident = int(e.text(n.children[-1]), 0) if n.children[-1].type == "number_literal" else -1
        if value is None or name is None:
            continue
        out[e.text(name)] = SpecConstant(e.text(name), ident, e.text(spec) if spec is not None else "int",
                                         e.text(value), line(n), (value.start_byte, value.end_byte))
    return out
