"""Result: what a command's ``--format json`` prints, as NumPy columns."""
from collections.abc import Mapping

import numpy as np


def _column(values):
    """float64 (None -> NaN) for numbers, bool for booleans, else an object array."""
    present = [v for v in values if v is not None]
    if present and all(isinstance(v, bool) for v in present) and len(present) == len(values):
        return np.array(values, dtype=bool)
    if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in present):
        return np.array([np.nan if v is None else v for v in values], dtype=np.float64)
    if present and all(isinstance(v, list) for v in present):
        try:
            return np.array(values, dtype=np.float64)  # vectors (n, 3), frames (n, 3, 3)
        except (ValueError, TypeError):
            pass
    out = np.empty(len(values), dtype=object)
    out[:] = values
    return out


class Result(Mapping):
    """A command's table: ``res["Xe_mm"]`` is a NumPy array (the CLI's column
    names, units in the names), ``res.columns`` the names in the CLI's order,
    ``res.summary`` a dict of the summary, ``len(res.rows)``... see ``n_rows``.
    """

    def __init__(self, command, columns, data, summary):
        self.command = command
        self.columns = list(columns)
        self._data = dict(data)
        self.summary = dict(summary)

    @classmethod
    def from_json(cls, command, doc):
        """From a table document ({"columns", "rows", "summary"}) or rod's solution."""
        if "columns" in doc and "rows" in doc:
            columns, rows = doc["columns"], doc["rows"]
            summary = doc.get("summary", {})
        elif "shape" in doc:  # rod: the stations along s, the rest is the summary
            rows = doc["shape"]
            columns = list(rows[0].keys()) if rows else ["s", "position", "frame", "force", "moment"]
            summary = {k: v for k, v in doc.items() if k != "shape"}
        elif "panels" in doc:  # study: one row per point of every series of every panel
            columns = ["panel", "series", "x", "y"]
            rows = [{"panel": p["title"], "series": s["name"], "x": x, "y": y}
                    for p in doc["panels"] for s in p["series"] for x, y in zip(s["x"], s["y"])]
            summary = {k: v for k, v in doc.items() if k != "panels"}
            summary["panels"] = [{k: v for k, v in p.items() if k != "series"} for p in doc["panels"]]
        else:
            raise RuntimeError(f"kneering.{command}: unexpected output (keys {sorted(doc)})")
        data = {c: _column([r.get(c) for r in rows]) for c in columns}
        return cls(command, columns, data, summary)

    @classmethod
    def from_csv_text(cls, command, text, summary=None):
        """From the CLI's CSV (header, rows, "# key=value" summary lines)."""
        import csv
        import io

        lines = [l for l in text.splitlines() if l.strip()]
        body = [l for l in lines if not l.startswith("#")]
        out_summary = dict(summary or {})
        for l in lines:
            if l.startswith("# ") and "=" in l:
                k, v = l[2:].split("=", 1)
                out_summary[k] = _scalar(v)
        reader = list(csv.reader(io.StringIO("\n".join(body))))
        columns, rows = reader[0], reader[1:]
        data = {c: _column([_scalar(r[i]) if i < len(r) else None for r in rows]) for i, c in enumerate(columns)}
        return cls(command, columns, data, out_summary)

    def __getitem__(self, column):
        try:
            return self._data[column]
        except KeyError:
            raise KeyError(f"{column!r} is not a column of kneering.{self.command} "
                           f"(columns: {', '.join(self.columns)})") from None

    def __iter__(self):
        return iter(self.columns)

    def __len__(self):
        return len(self.columns)

    @property
    def n_rows(self):
        """Number of rows (e.g. angles of a sweep)."""
        return len(self._data[self.columns[0]]) if self.columns else 0

    def to_pandas(self):
        """A pandas DataFrame of the columns (needs pandas: Debian python3-pandas)."""
        try:
            import pandas as pd
        except ImportError as e:
            raise ImportError("Result.to_pandas() needs pandas (Debian: apt-get install python3-pandas)") from e
        df = pd.DataFrame({c: (list(v) if v.ndim > 1 else v) for c, v in self._data.items()}, columns=self.columns)
        df.attrs["summary"] = self.summary
        return df

    def __repr__(self):
        return (f"<kneering.Result of {self.command}: {self.n_rows} rows x {len(self.columns)} columns "
                f"({', '.join(self.columns[:6])}{', ...' if len(self.columns) > 6 else ''})>")


def _scalar(text):
    t = text.strip()
    if t in ("true", "false"):
        return t == "true"
    try:
        return float(t)
    except ValueError:
        return t
