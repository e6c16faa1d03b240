# The same checks as .ci/run, before each commit: `pre-commit install` once, then they run
# on `git commit` (or by hand: `pre-commit run --all-files`). They use the project's own
# environment (`pip install -e '.[test]'`), so the versions are those of pyproject.toml.
repos:
  - repo: local
    hooks:
      - id: ruff
        name: ruff check
        entry: ruff check src cli tests benchmarks
        language: system
        pass_filenames: false
        types: [python]
      - id: mypy
        name: mypy
        entry: python -m mypy
        language: system
        pass_filenames: false
        types: [python]
