"""tetherdyn's test suite (not installed).

This file makes ``tests`` a package only so that ``tests._peers`` is importable under one name:
pytest imports ``tests/conftest.py`` as ``tests.conftest`` and so puts the repository root on
``sys.path`` (import mode "prepend"), whether it is started as ``pytest`` or ``python -m pytest``
and from any folder. The folders below keep no ``__init__.py``: their test modules are imported
by their basename, which must therefore be unique across the suite.
"""
