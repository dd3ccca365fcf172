"""The SetItUp paper's task families, one module (and entry point) per family."""
