site_name: shaderdbg
site_description: Make GLSL fragment shaders show their numbers.
docs_dir: docs
strict: true
exclude_docs: |
  pictures.py
theme:
  name: material
  features:
    - content.code.copy
    - navigation.sections
    - navigation.top
markdown_extensions:
  - admonition
  - attr_list
  - tables
  - toc:
      permalink: true
  - pymdownx.highlight
  - pymdownx.superfences
  - pymdownx.snippets:
      base_path: ["."]
      check_paths: true
  - mkdocs-click
plugins:
  - search
  - mkdocstrings:
      handlers:
        python:
          paths: ["."]
          options:
            docstring_style: google
            docstring_options:
              # the docstrings name several parameters on one line ("set, vary: as for inspect")
              warn_unknown_params: false
              warn_missing_types: false
            show_source: false
            show_root_heading: true
            heading_level: 3
# A new page is one line: docs/<topic>.md under "Topics" (or the section it belongs to).
nav:
  - Home: index.md
  - Tutorial: tutorial.md
  - How-to:
      - how-to/check.md
      - how-to/grade.md
      - how-to/pytest.md
      - how-to/serve.md
      - how-to/dialects.md
      - how-to/legacy.md
  - Reference:
      - reference/commands.md
      - reference/inspect.md
      - reference/trace.md
      - reference/scene.md
      - reference/output.md
      - reference/hazards.md
      - reference/measure.md
      - reference/bundled.md
      - reference/limits.md
      - reference/api.md
  - Explanation:
      - explanation/how-it-works.md
      - explanation/tolerances.md
  - Topics:
      - debugging.md
      - preprocessor.md
      - outputs.md
      - serve-requests.md
      - determinism.md
      - assignments-and-scopes.md
      - marking.md
      - grading-a-class.md
      - correspondence.md
      - diagnosis.md
      - development.md
