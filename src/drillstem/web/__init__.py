"""The web page and JSON API of drillstem (``drillstem serve``): FastAPI, run with uvicorn."""
