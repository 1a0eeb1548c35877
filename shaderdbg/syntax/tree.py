"""GLSL source to a syntax tree (tree-sitter-glsl-spec): one pass that collects declarations, scopes, statements and assignments."""

from __future__ import annotations

import functools
import re
import warnings

import tree_sitter
import tree_sitter_glsl_spec

from .model import BUILTIN_OUT_ARGS, STATEMENT_TYPES, Block, Function, ShaderInfo, Site, Statement, Variable


@functools.cache
def _parser() -> tree_sitter.Parser:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)
        language = tree_sitter.Language(tree_sitter_glsl_spec.language())
    return tree_sitter.Parser(language)


def parse(source: str) -> ShaderInfo:
    """Parse GLSL source.

    Args:
        source: the shader's text.

    Returns:
        A ShaderInfo. Syntax errors become entries of ``errors``, never exceptions.
    """
    return _parse_cached(source)


@functools.lru_cache(maxsize=64)
def _parse_cached(source: str) -> ShaderInfo:
    data = source.encode()
    return _Walker(source, data).run(syntax_tree(source).root_node)


@functools.lru_cache(maxsize=64)
def syntax_tree(source: str) -> tree_sitter.Tree:
    """The tree-sitter tree of GLSL source, for passes that rewrite it (legacy/) or look at
    its calls (instrument/hazards.py). Cached: treat it as read-only.

    Args:
        source: the shader's text.

    Returns:
        The tree; byte offsets are into ``source.encode()``. A word that is a keyword only in later
        GLSL and that this shader uses as a name (``float sample[3];`` in GLSL 3.30) reads in the
        tree's own text with its last letter as ``_`` (``sampl_``): the grammar knows the keyword.
    """
    return _parser().parse(_masked(source))


#: qualifiers the grammar always takes as keywords, by the desktop (and ES) version that made them
#: keywords and the extension that brings them earlier; before it, GLSL lets a shader use them as names
_LATER_KEYWORDS = {
    "sample": (400, 320, "GL_ARB_gpu_shader5"), "patch": (400, 320, "GL_ARB_tessellation_shader"),
    "precise": (400, 320, "GL_ARB_gpu_shader5"), "subroutine": (400, 10_000, "GL_ARB_shader_subroutine"),
    "coherent": (420, 310, "GL_ARB_shader_image_load_store"), "restrict": (420, 310, "GL_ARB_shader_image_load_store"),
    "readonly": (420, 310, "GL_ARB_shader_image_load_store"), "writeonly": (420, 310, "GL_ARB_shader_image_load_store"),
    "buffer": (430, 310, "GL_ARB_shader_storage_buffer_object"), "shared": (430, 310, "GL_ARB_compute_shader"),
}
_LATER_RE = re.compile(rb"\b(" + "|".join(_LATER_KEYWORDS).encode() + rb")\b")


_VERSION_RE = re.compile(r"^[ \t]*#[ \t]*version[ \t]+(\d+)[ \t]*(\w*)", re.M)


@functools.lru_cache(maxsize=64)
def _version(source: str) -> tuple[int | None, str]:
    """The shader's ``#version``, read once per source for the keyword mask and the walker.

    Args:
        source: the shader's text.

    Returns:
        (its number, or None where none is written; its profile: "core", "es", … or "").
    """
    m = _VERSION_RE.search(source)
    return (int(m.group(1)), m.group(2)) if m else (None, "")


def later_keywords_as_names(source: str) -> set[str]:
    """The words of ``_LATER_KEYWORDS`` that this shader's version lets it use as names, and that it
    does (``buffer`` in GLSL 3.30: a program that enables storage buffers cannot compile it)."""
    found = {k.decode() for k in _LATER_RE.findall(source.encode())}
    if not found:
        return set()
    number, profile = _version(source)
    since = 1 if profile == "es" else 0
    return {w for w in found if (number or 110) < _LATER_KEYWORDS[w][since] and _LATER_KEYWORDS[w][2] not in source}


def _masked(source: str) -> bytes:
    """The source as bytes, each later keyword used as a name made a name the grammar takes (the
    same length, so every byte offset holds)."""
    names = later_keywords_as_names(source)
    data = source.encode()
    if not names:
        return data
    return _LATER_RE.sub(lambda k: k.group(1)[:-1] + b"_" if k.group(1).decode() in names else k.group(1), data)


class _Walker:
    """One pass over the tree collecting declarations, statements and assignments."""

    def __init__(self, source: str, data: bytes):
        self.source, self.data = source, data
        self.structs: dict[str, list] = {}
        self.globals: list[Variable] = []
        self.functions: list[Function] = []
        self.locals: list[Variable] = []
        self.statements: list[Statement] = []
        self.discards: list[tuple[int, int, str]] = []
        self.errors: list[tuple[int, str]] = []
        self.blocks: list[Block] = []
        self.redeclared: list[Variable] = []
        self.calls: list[tuple[tree_sitter.Node, str]] = []
        self.assigns: list[tuple[tree_sitter.Node, tree_sitter.Node, str]] = []
        self.inits: list[tuple[Variable, tree_sitter.Node, str]] = []

    def text(self, node) -> str:
        return self.data[node.start_byte:node.end_byte].decode()

    def run(self, root) -> ShaderInfo:
        first_decl = len(self.data)
        for child in root.children:
            if child.type in ("declaration", "function_definition") and first_decl == len(self.data):
                first_decl = child.start_byte
            self.top_level(child)
        self.find_errors(root)
        self.resolve_assignments()
        number, profile = _version(self.source)
        return ShaderInfo(
            source=self.source, version=number, version_profile=profile,
            structs=self.structs, globals=self.globals, functions=self.functions,
            locals=self.locals, statements=self.statements, discards=self.discards,
            errors=self.errors, first_declaration=first_decl, blocks=self.blocks, redeclared=self.redeclared,
        )

    # -- declarations -----------------------------------------------------------------

    def top_level(self, node) -> None:
        if node.type == "declaration":
            for var in self.declaration(node, function=None, scope=(node.end_byte, len(self.data))):
                # a built-in redeclared (`layout(origin_upper_left) in vec4 gl_FragCoord;`) stays the built-in
                (self.redeclared if var.name.startswith("gl_") else self.globals).append(var)
        elif node.type == "function_definition":
            self.function_definition(node)
        elif node.type.startswith("preproc_") and node.type not in ("preproc_version",):
            # conditional blocks hold declarations and functions too
            for child in node.children:
                if child.type in ("declaration", "function_definition") or child.type.startswith("preproc_"):
                    self.top_level(child)

    def declaration(self, node, function, scope) -> list[Variable]:
        """Variables declared by a `declaration`/`local_declaration` node."""
        out = []
        dlist = next((c for c in node.children if c.type == "declarator_list"), None)
        for struct in descendants(node, "struct_specifier"):
            self.struct(struct)
        if dlist is None:
            if function is None and node.child_by_field_name("name") is not None and any(
                    c.type == "field_declaration_list" for c in node.children):
                self.block(node)
            return out
        base_type, qualifier, qual_node = "", "", None
        for decl in (c for c in dlist.children if c.type == "declarator"):
            type_node = next((c for c in decl.children if c.type == "type"), None)
            if type_node is not None:
                base_type, qualifier, qual_node = self.type_of(type_node)
            name = decl.child_by_field_name("name")
            if name is None:
                continue
            array = tuple(self.array_dims(c) for c in decl.children if c.type == "array_specifier")
            storage = self.storage_of(qualifier, function)
            var = Variable(
                name=self.text(name), type=_strip_array(base_type), array=array + _type_array(base_type),
                storage=storage, function=function, line=decl.start_point[0] + 1,
                scope=(decl.end_byte, scope[1]) if function else scope, qualifier=qualifier,
                decl=(node.start_byte, node.end_byte),
                qualifier_span=(qual_node.start_byte, qual_node.end_byte) if qual_node else None,
                name_span=(name.start_byte, name.end_byte), init_span=_init_span(decl),
            )
            out.append(var)
            if decl.child_by_field_name("value") is not None and function is not None:
                self.inits.append((var, node, function))
        return out

    def type_of(self, type_node) -> tuple[str, str, object]:
        """(type name with any array suffix, qualifier text, qualifier node) of a `type` node."""
        qual = next((c for c in type_node.children if c.type == "type_qualifier"), None)
        spec = next((c for c in type_node.children if c.type == "type_specifier"), None)
        type_name = ""
        if spec is not None:
            struct = next((c for c in spec.children if c.type == "struct_specifier"), None)
            if struct is not None:
                type_name = self.text(struct.child_by_field_name("name")) if struct.child_by_field_name("name") else ""
            else:
                type_name = re.sub(r"\s+", "", self.text(spec))
        return type_name, self.text(qual) if qual is not None else "", qual

    def array_dims(self, node) -> str:
        return self.text(node).strip()[1:-1].strip()

    def storage_of(self, qualifier: str, function: str | None) -> str:
        words = set(re.sub(r"layout\s*\([^)]*\)", " ", qualifier).split())
        if function is not None:
            return "local"          # a `const` local is a local: it exists only inside its function
        for word in ("uniform", "in", "out", "const", "buffer"):
            if word in words:
                return word
        if {"attribute", "varying"} & words:
            return "in"
        return "local" if function else "global"

    def struct(self, node) -> None:
        name = node.child_by_field_name("name")
        fields_node = next((c for c in node.children if c.type == "field_declaration_list"), None)
        if name is None or fields_node is None:
            return
        self.structs[self.text(name)] = [f[:3] for f in self.fields(fields_node)]

    def fields(self, fields_node) -> list[tuple[str, str, tuple[str, ...], str]]:
        """(name, type, array dims, declaration text without qualifiers) of each field."""
        out = []
        for fdecl in (c for c in fields_node.children if c.type == "field_declaration"):
            spec = next((c for c in fdecl.children if c.type == "type_specifier"), None)
            ftype = re.sub(r"\s+", "", self.text(spec)) if spec is not None else ""
            dlist = next((c for c in fdecl.children if c.type == "field_declarator_list"), None)
            plain = f"{self.text(spec)} {self.text(dlist)};" if spec is not None and dlist is not None else ""
            for fd in descendants(fdecl, "field_declarator"):
                fname = fd.child_by_field_name("name")
                arr = tuple(self.array_dims(c) for c in fd.children if c.type == "array_specifier")
                out.append((self.text(fname), _strip_array(ftype), arr + _type_array(ftype), plain))
        return out

    def block(self, node) -> None:
        """An interface block (``in VS_OUT { vec3 n; } fs_in;``, ``uniform Block { ... };``)."""
        name = node.child_by_field_name("name")
        fields_node = next(c for c in node.children if c.type == "field_declaration_list")
        qual = next((c for c in node.children if c.type == "type_qualifier"), None)
        qualifier = self.text(qual) if qual is not None else ""
        storage = self.storage_of(qualifier, None)
        instance = node.child_by_field_name("instance_name")
        fields = self.fields(fields_node)
        arrays = tuple(self.array_dims(c) for c in node.children if c.type == "array_specifier")
        if self.text(name).startswith("gl_"):     # `out gl_PerVertex { … };`: the built-ins, redeclared
            return
        block = Block(self.text(name), storage, self.text(instance) if instance else None, arrays,
                      fields, (node.start_byte, node.end_byte))
        self.blocks.append(block)
        scope = (node.end_byte, len(self.data))
        line = node.start_point[0] + 1
        if instance is not None:
            self.structs[block.name] = [f[:3] for f in fields]
            self.globals.append(Variable(block.instance, block.name, arrays, storage, None, line, scope,
                                         qualifier, decl=block.span, block=block.name,
                                         name_span=(instance.start_byte, instance.end_byte)))
        else:
            for fname, ftype, farr, _ in fields:
                self.globals.append(Variable(fname, ftype, farr, storage, None, line, scope, qualifier,
                                             decl=block.span, block=block.name))

    def function_definition(self, node) -> None:
        fdecl = next((c for c in node.children if c.type == "function_declarator"), None)
        body = next((c for c in node.children if c.type == "compound_statement"), None)
        if fdecl is None or body is None:
            return
        name_node = fdecl.child_by_field_name("name")
        fname = self.text(name_node)
        ret = fdecl.child_by_field_name("return_type")
        params = []
        plist = fdecl.child_by_field_name("parameters")
        for p in (c for c in plist.children if c.type == "parameter_declaration") if plist else ():
            pname = p.child_by_field_name("name")
            if pname is None:
                continue
            qual = next((c for c in p.children if c.type == "type_qualifier"), None)
            words = self.text(qual).split() if qual is not None else []
            mode = "inout" if "inout" in words else "out" if "out" in words else "in"
            ptype = re.sub(r"\s+", "", self.text(p.child_by_field_name("type")))
            arr = tuple(self.array_dims(c) for c in p.children if c.type == "array_specifier")
            params.append(Variable(
                name=self.text(pname), type=_strip_array(ptype), array=arr + _type_array(ptype),
                storage="param", function=fname, line=p.start_point[0] + 1,
                scope=(body.start_byte, body.end_byte), qualifier=self.text(qual) if qual else "",
                param_mode=mode, decl=(p.start_byte, p.end_byte), name_span=(pname.start_byte, pname.end_byte),
            ))
        func = Function(fname, self.text(ret) if ret else "void", params, node.start_point[0] + 1,
                        (body.start_byte, body.end_byte), (name_node.start_byte, name_node.end_byte))
        self.functions.append(func)
        for p in params:
            if p.param_mode != "out":
                p.assignments.append(Site("body", body.start_byte, body.end_byte, p.line, fname))
        self.body(body, fname, (body.start_byte, body.end_byte))

    # -- statements -------------------------------------------------------------------

    def body(self, node, function: str, scope: tuple[int, int]) -> None:
        """Walk everything inside a function body."""
        for child in node.children:
            self.visit(child, function, scope, parent=node)

    def visit(self, root, function, scope, parent) -> None:
        """Walk a subtree in source order with a stack, not recursion (400 nested ifs compile)."""
        stack = [(root, scope, parent)]
        while stack:
            node, scope, parent = stack.pop()
            children = self.visit_one(node, function, scope, parent)
            stack.extend(reversed(children))

    def visit_one(self, node, function, scope, parent) -> list:
        """Record one node; returns its children to walk, each with its scope and parent."""
        t = node.type
        in_for_header = parent.type == "for_statement" and node != parent.child_by_field_name("body")
        if t in STATEMENT_TYPES and not in_for_header:
            self.statements.append(Statement(
                t, node.start_byte, node.end_byte, node.start_point[0] + 1, node.end_point[0] + 1,
                function, in_list=parent.type == "statement_list"))
        if t == "discard_statement":
            self.discards.append((node.start_byte, node.end_byte, function))
        if t == "local_declaration":
            block_end = scope[1]
            self.locals.extend(self.declaration(node, function, (node.start_byte, block_end)))
        elif t in ("assignment_expression", "update_expression"):
            target = node.child_by_field_name("left") or node.child_by_field_name("argument")
            if target is not None:
                self.assigns.append((target, node, function))
        elif t == "function_call":
            self.calls.append((node, function))
        if t == "compound_statement":
            scope = (node.start_byte, node.end_byte)
        elif t == "for_statement":
            scope = (node.start_byte, node.end_byte)
        children = []
        for child in node.children:
            if t == "local_declaration" and child.type == "declarator_list":
                # initialisers may hold calls and assignments; declarators are done
                for sub in walk(child):
                    if sub.type == "function_call":
                        self.calls.append((sub, function))
                    elif sub.type in ("assignment_expression", "update_expression"):
                        target = sub.child_by_field_name("left") or sub.child_by_field_name("argument")
                        if target is not None:
                            self.assigns.append((target, sub, function))
                continue
            children.append((child, scope, node))
        return children

    def find_errors(self, root) -> None:
        for node in descendants(root, "ERROR"):
            self.errors.append((node.start_point[0] + 1, self.text(node)[:60]))
        stack = [root]
        while stack:
            n = stack.pop()
            if n.is_missing:
                self.errors.append((n.start_point[0] + 1, f"missing {n.type}"))
            stack.extend(n.children)

    # -- assignments ------------------------------------------------------------------

    def resolve_assignments(self) -> None:
        """Attach every assignment (=, op=, ++, declarations, out arguments) to its variable."""
        info = ShaderInfo(self.source, None, "", self.structs, self.globals, self.functions,
                          self.locals, self.statements, [], [], 0)
        for var, node, function in self.inits:
            self.add_site(var, self.site_of(node, function))
        for target, node, function in self.assigns:
            self.attach(info, target, node, function)
        functions = {f.name: f for f in self.functions}
        for call, function in self.calls:
            callee = call.child_by_field_name("function")
            args = call.child_by_field_name("arguments")
            if callee is None or args is None:
                continue
            name = self.text(callee)
            arg_nodes = [c for c in args.children if c.is_named and c.type != "comment"]
            if name in functions:
                positions = [i for i, p in enumerate(functions[name].params) if p.param_mode != "in"]
            else:
                positions = list(BUILTIN_OUT_ARGS.get(name, ()))
            for i in positions:
                if i < len(arg_nodes):
                    self.attach(info, arg_nodes[i], call, function)

    def attach(self, info: ShaderInfo, target, node, function) -> None:
        base = _base_identifier(target)
        if base is None:
            return
        var = info.visible(self.text(base), base.start_byte)
        if var is not None:
            self.add_site(var, self.site_of(node, function))

    @staticmethod
    def add_site(var: Variable, site: Site | None) -> None:
        if site is not None and all((s.kind, s.start) != (site.kind, site.start) for s in var.assignments):
            var.assignments.append(site)

    def site_of(self, node, function) -> Site | None:
        """Where a capture goes to see the effect of the expression `node`: in the expression itself
        when it is an assignment inside another expression (it runs there, as often as it runs: a loop
        header's update on its last run too, one arm of a ternary, before a `return` that uses it),
        else after (or around) its statement."""
        statement = self.statement_site(node, function)
        parent = node.parent
        if node.type in ("assignment_expression", "update_expression") and parent is not None \
                and parent.type != "expression_statement":
            target = node.child_by_field_name("left") or node.child_by_field_name("argument")
            return Site("expr", node.start_byte, node.end_byte, node.start_point[0] + 1, function,
                        target=(target.start_byte, target.end_byte), fallback=statement)
        return statement

    def statement_site(self, node, function) -> Site | None:
        """The statement-level site of the expression `node` (see ``site_of``)."""
        child, parent = node, node.parent
        while parent is not None:
            if parent.type == "for_statement" and child != parent.child_by_field_name("body"):
                body = parent.child_by_field_name("body")
                return Site("body", body.start_byte, body.end_byte, node.start_point[0] + 1, function)
            if child.type in STATEMENT_TYPES and child.type != "compound_statement":
                kind = "after" if parent.type == "statement_list" else "wrap"
                return Site(kind, child.start_byte, child.end_byte, child.start_point[0] + 1, function)
            child, parent = parent, parent.parent
        return None


def walk(node):
    """Every node under `node` (itself included), in source order (pre-order), without recursion."""
    stack = [node]
    while stack:
        n = stack.pop()
        yield n
        stack.extend(reversed(n.children))


def descendants(node, type_name: str):
    """Every node of `type_name` under `node` (itself included), in source order."""
    return (n for n in walk(node) if n.type == type_name)


def _base_identifier(node):
    while node is not None and node.type in ("field_expression", "subscript_expression",
                                              "parenthesized_expression"):
        node = node.child_by_field_name("argument") or (node.named_children[0] if node.named_children else None)
    return node if node is not None and node.type == "identifier" else None


def _strip_array(type_name: str) -> str:
    return type_name.split("[", 1)[0]


def _type_array(type_name: str) -> tuple[str, ...]:
    return tuple(m.strip() for m in re.findall(r"\[([^\]]*)\]", type_name))


def _init_span(decl):
    """The bytes of a declarator's `= value`, or None without an initializer."""
    value = decl.child_by_field_name("value")
    equals = next((c for c in decl.children if c.type == "="), None)
    return (equals.start_byte, value.end_byte) if value is not None and equals is not None else None
