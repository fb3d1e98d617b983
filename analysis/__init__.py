"""Reading run directories back: statistics, plots, reports and pictures of gaits."""
