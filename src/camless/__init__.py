"""camless: reproduction of the thesis "Charge Mixing Model and Robust Tracking Control for
Mechatronic Engines"."""

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("camless")
except PackageNotFoundError:  # pragma: no cover - running from a source tree without install
    __version__ = "0.0.0+unknown"

__all__ = ["__version__"]
