"""Terminal tables and written reports of results."""
