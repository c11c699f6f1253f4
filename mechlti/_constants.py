"""Physical constants shared by the package (one home for each)."""

__all__: list[str] = []  # private module

G = 9.81  # acceleration of gravity, the value the book uses throughout [m/s²]
