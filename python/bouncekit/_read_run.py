"""read_run: a CFD run's outputs (``bouncekit cfd CASE --out DIR``) as NumPy arrays."""

import io
import json
import os

import numpy as np


class Run:
    """A finished (or checkpointed) CFD run.

    timeseries  the columns of DIR/timeseries.csv: a dict of NumPy arrays, or a
                pandas DataFrame where pandas is installed (``pandas=False``: always the dict)
    summary     DIR/summary.json as a dict (None while the run has not ended)
    comments    the provenance lines of the time series (code version, case parameters)
    """

    def __init__(self, path, timeseries, summary, comments):
        self.path, self.timeseries, self.summary, self.comments = path, timeseries, summary, comments

    def __repr__(self):
        status = self.summary.get("status") if self.summary else "no summary.json"
        n = len(next(iter(self.timeseries.values()))) if len(self.timeseries) else 0
        return f"<bouncekit.Run {self.path}: {n} rows, {status}>"


def _read_csv(path):
    comments, lines = [], []
    with open(path, encoding="utf-8") as f:
        for line in f:
            if line.startswith("#"):
                comments.append(line[1:].strip())
            elif line.strip():
                lines.append(line)
    if not lines:
        raise ValueError(f"{path}: no header row")
    names = lines[0].strip().split(",")
    if len(lines) == 1:
        data = np.empty((0, len(names)))
    else:
        data = np.loadtxt(io.StringIO("".join(lines[1:])), delimiter=",", ndmin=2)  # %.17g: every bit
    if data.shape[1] != len(names):
        raise ValueError(f"{path}: {data.shape[1]} columns in the rows, {len(names)} in the header")
    return names, data, comments


def read_run(path, pandas=None):
    """The outputs of a CFD run folder: its time series and its summary.json (see Run).

    Raises ValueError when DIR holds no timeseries.csv (not a run folder).
    """
    path = os.fspath(path)
    ts = os.path.join(path, "timeseries.csv")
    if not os.path.isfile(ts):
        raise ValueError(f"{path}: no timeseries.csv: not the output folder of `bouncekit cfd`")
    names, data, comments = _read_csv(ts)
    columns = {n: data[:, k].copy() for k, n in enumerate(names)}
    if pandas is not False:
        try:
            import pandas as pd
            columns = pd.DataFrame(columns)
        except ImportError:
            if pandas:
                raise
    summary = None
    sj = os.path.join(path, "summary.json")
    if os.path.isfile(sj):
        with open(sj, encoding="utf-8") as f:
            summary = json.load(f)
    return Run(path, columns, summary, comments)
