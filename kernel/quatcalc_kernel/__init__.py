"""A Jupyter kernel for quatcalc, an exact calculator for quaternions and dual quaternions.

One long-lived ``quatcalc --serve`` process per notebook (so variables live across cells); each
value shows as text/plain (unicode), text/latex and, for a drawing, image/svg+xml; errors as
Jupyter errors with the line and the caret. See ``quatcalc(1)``, OUTPUT FORMATS, for the protocol.
"""
