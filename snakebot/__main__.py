"""``python -m snakebot``: the same as the ``snakebot`` command."""

from snakebot.entry import main

raise SystemExit(main())
