"""allmin.results: a results folder of `allmin simulate` read back (results.csv as named numpy
columns, summary.json as a dict), for allmin.plot and users' own analyses."""
import csv
import errno
import json
import os

import numpy as np

from allmin._allmin import column_group


class PlotError(Exception):
    """Bad input: the message is one line naming the file, line or option."""


class ResultsNotFoundError(PlotError, FileNotFoundError):
    """A results folder or CSV file that does not exist: a PlotError (one line naming it) and
    a FileNotFoundError (errno ENOENT, filename)."""

    def __init__(self, message, filename):
        PlotError.__init__(self, message)
        self.errno = errno.ENOENT
        self.strerror = os.strerror(errno.ENOENT)
        self.filename = filename

    __str__ = Exception.__str__  # the one line, not OSError's "[Errno 2] ..."



class Results:
    """A results folder: results.csv as named numpy columns, summary.json as a dict."""

    def __init__(self, folder):
        self.folder = folder
        if not os.path.isdir(folder):
            message = ("%s: no such results folder (run 'allmin simulate SCENARIO -o %s' first)"
                       % (folder, folder))
            if os.path.exists(folder):
                raise PlotError(message)
            raise ResultsNotFoundError(message, folder)
        self.csv_path = os.path.join(folder, "results.csv")
        if not os.path.isfile(self.csv_path):
            raise ResultsNotFoundError("%s: missing (not a results folder of 'allmin simulate')"
                                       % self.csv_path, self.csv_path)
        self.columns, self.data = read_csv(self.csv_path)
        self.index = {c: i for i, c in enumerate(self.columns)}
        self.summary = {}
        summary_path = os.path.join(folder, "summary.json")
        if os.path.isfile(summary_path):
            try:
                with open(summary_path, encoding="utf-8") as f:
                    self.summary = json.load(f)
            except (ValueError, UnicodeDecodeError) as e:
                raise PlotError("%s: not valid JSON (%s)" % (summary_path, e)) from None
            if not isinstance(self.summary, dict):
                raise PlotError("%s: not a JSON object" % summary_path)

    def __getitem__(self, column):
        return self.data[:, self.index[column]]

    @property
    def time(self):
        return self["time"]

    def group(self, group):
        """The columns of a results column group ("a", "contact", ...), in file order."""
        return [c for c in self.columns if column_group(c) == group]

    def name(self):
        scenario = self.summary.get("scenario")
        if isinstance(scenario, str) and scenario:
            return os.path.splitext(os.path.basename(scenario))[0]
        return os.path.basename(os.path.normpath(self.folder))

    def title(self, what):
        text = "%s: %s" % (self.name(), what)
        if self.summary.get("complete") is False:
            text += "  (incomplete run, stopped at t = %.4g s)" % self.time[-1]
        return text


def read_csv(path):
    """Header and (rows, columns) float array; raises PlotError naming the file and line."""
    try:
        with open(path, newline="", encoding="utf-8") as f:
            rows = list(csv.reader(f))
    except (UnicodeDecodeError, csv.Error) as e:
        raise PlotError("%s: not a readable CSV file (%s)" % (path, e)) from None
    except FileNotFoundError:
        raise ResultsNotFoundError("%s: no such file" % path, path) from None
    except OSError as e:
        raise PlotError("%s: cannot read (%s)" % (path, e.strerror)) from None
    if not rows or not any(field.strip() for field in rows[0]):
        raise PlotError("%s:1: empty file, expected a header line starting with 'time'" % path)
    header = [h.strip() for h in rows[0]]
    if header[0] != "time":
        raise PlotError("%s:1: the first column is '%s', expected 'time'" % (path, header[0]))
    seen = set()
    for name in header:
        if not name:
            raise PlotError("%s:1: the header has an empty column name" % path)
        if name in seen:
            raise PlotError("%s:1: column '%s' appears twice" % (path, name))
        seen.add(name)
    values = []
    for n, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            raise PlotError("%s:%d: %d fields, the header has %d (truncated or garbled file)"
                            % (path, n, len(row), len(header)))
        try:
            values.append([float(x) for x in row])
        except ValueError:
            for name, x in zip(header, row):
                try:
                    float(x)
                except ValueError:
                    raise PlotError("%s:%d: column '%s': '%s' is not a number"
                                    % (path, n, name, x)) from None
    if not values:
        raise PlotError("%s: no data rows after the header" % path)
    return header, np.array(values, dtype=float)
