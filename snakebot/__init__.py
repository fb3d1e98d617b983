"""The ``snakebot`` command line: one entry point, one subcommand per capability."""
