"""``python -m tetherdyn``: the ``tetherdyn`` command line."""

if __name__ == "__main__":
    from tetherdyn.cli.main import main

    raise SystemExit(main())
