"""rigkit: meshes, sketches and face scans to animation-ready rigs."""

__version__ = "0.1.0"
