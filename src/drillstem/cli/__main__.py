"""``python -m drillstem.cli``: the same as the ``drillstem`` command."""

from .main import main

main()
