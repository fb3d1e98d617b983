"""``python -m snakebot``: the same as the ``snakebot`` command."""

from snakebot.cli import main

raise SystemExit(main())
