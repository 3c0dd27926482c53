"""avdtc — compile descriptive English into a scene language and a settled 3D stage."""

__version__ = "0.1.0"
