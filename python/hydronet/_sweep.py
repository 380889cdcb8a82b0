"""Sweep results as NumPy arrays (and a pandas DataFrame where pandas is installed)."""
import json
import os

import numpy as np


class SweepResult:
    """A full-factorial design sweep: one row per grid point.

    Attributes (NumPy arrays have one row per evaluated point, sorted by index):
      variables      names of the varied parameters, in grid order (the last runs fastest)
      metrics        metric keys (as in `hydronet sweep --json`), units in `units`
      index          grid point indices, int array (N,)
      values         variable values, float array (N, V) [SI; speed_kmh in km/h]
      results        metric values, float array (N, M); NaN where a point failed
      converged      bool array (N,): the RMS grid converged at that point
      errors         {index: message} of the points that failed
      document       the whole result as the JSON document `hydronet sweep --json` writes
    """

    def __init__(self, document):
        self.document = document
        self.variables = [v["name"] for v in document["variables"]]
        self.metrics = list(document["metrics"])
        self.units = dict(document["units"])
        points = document["points"]
        self.index = np.array([p["index"] for p in points], dtype=np.int64)
        self.values = np.array([p["values"] for p in points], dtype=float).reshape(len(points), len(self.variables))
        self.results = np.array([[np.nan if x is None else x for x in p["metrics"]] for p in points],
                                dtype=float).reshape(len(points), len(self.metrics))
        self.converged = np.array([bool(p["converged"]) for p in points], dtype=bool)
        self.errors = {p["index"]: p["error"] for p in points if "error" in p}

    @classmethod
    def from_json(cls, text):
        """From the text of a sweep result (what `hydronet sweep --json` writes)."""
        return cls(json.loads(text))

    @classmethod
    def load(cls, path):
        """Reads a sweep result file written by `hydronet sweep --json` or `hydronet merge`."""
        with open(os.fspath(path), encoding="utf-8") as f:
            return cls(json.load(f))

    def column(self, name):
        """The column of a variable or a metric, as a float array (N,)."""
        if name in self.variables:
            return self.values[:, self.variables.index(name)]
        if name in self.metrics:
            return self.results[:, self.metrics.index(name)]
        raise KeyError(f"{name!r} is neither a variable ({', '.join(self.variables)}) "
                       f"nor a metric of the sweep")

    def to_dict(self):
        """{column: array}: index, the variables, the metrics and converged."""
        d = {"index": self.index}
        for i, v in enumerate(self.variables):
            d[v] = self.values[:, i]
        for j, k in enumerate(self.metrics):
            d[k] = self.results[:, j]
        d["converged"] = self.converged
        return d

    def to_pandas(self):
        """A pandas DataFrame with the columns of to_dict() (needs pandas; hydronet does not)."""
        try:
            import pandas as pd
        except ImportError as e:  # pandas is optional
            raise ImportError("SweepResult.to_pandas() needs pandas (Debian: apt install python3-pandas); "
                              "to_dict() gives the same columns as NumPy arrays") from e
        return pd.DataFrame(self.to_dict())

    def __len__(self):
        return len(self.index)

    def __repr__(self):
        return (f"<hydronet.SweepResult {len(self)} points, variables {self.variables}, "
                f"{len(self.metrics)} metrics>")
