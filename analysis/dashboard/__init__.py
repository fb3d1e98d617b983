"""``snakebot dashboard``: a live web page over runs and campaigns (docs/dashboard.md)."""
