"""Experimental Wiener and Hammerstein GFRFs from sine-sweep records, thesis section 3.4."""
