# pip install pre-commit && pre-commit install: the checks a commit must pass, run on the staged files.
# Local hooks, with the tools of the project's own environment (pip install -e ".[test]").
repos:
  - repo: local
    hooks:
      - id: ruff
        name: ruff check (the rules in pyproject.toml)
        entry: ruff check --force-exclude
        language: system
        types: [python]
      - id: ruff-format
        name: ruff format (the files a commit touches; the tree is not reformatted wholesale)
        entry: ruff format --force-exclude
        language: system
        types: [python]
      - id: mypy
        name: mypy (the package; settings in pyproject.toml)
        entry: mypy
        language: system
        pass_filenames: false
        files: ^caad_sim/.*\.py$
      - id: layers
        name: the import contract (tests/test_layers.py)
        entry: python -m pytest -q -n0 -p no:cacheprovider tests/test_layers.py
        language: system
        pass_filenames: false
        files: ^caad_sim/.*\.py$
