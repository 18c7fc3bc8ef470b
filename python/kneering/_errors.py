"""kneering's exceptions (bad input is a plain ValueError with the CLI's message)."""
import math


class ConvergenceError(RuntimeError):
    """A solve did not converge (the CLI's exit 3); no result is returned.

    ``residual`` is the solver's final ||C||_inf (normalized), NaN when the
    message does not give it.
    """

    def __init__(self, message: str, residual: float = math.nan):
        super().__init__(message)
        self.residual = float(residual)


class KneeringWarning(UserWarning):
    """A warning the CLI prints on stderr ("kneering-cli: warning: ...")."""
