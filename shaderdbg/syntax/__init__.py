"""parse: GLSL text in, a syntax tree and what it declares out (variables, types, scopes, statements, assignments)."""

from .model import Block, Function, ShaderInfo, Site, Statement, Variable
from .tree import descendants, parse, syntax_tree

__all__ = ["parse", "syntax_tree", "descendants", "ShaderInfo", "Variable", "Block", "Function", "Statement", "Site"]
