"""The data file of a report's question: its numbers under the data's identifiers, their words beside.

A table is written as CSV (``s2q3.csv``) whose header is the data's identifiers (``ph_period_a4_s``),
with a W3C CSVW metadata file beside it (``s2q3.csv-metadata.json``, *Metadata Vocabulary for
Tabular Data*) that gives each column's words in every language of the catalogue
(``rdfs:label``, ``columns.<id>``). A dataset is written as NetCDF: each variable keeps its
identifier, its ``units`` and ``long_name``, and gains ``label_<lang>`` attributes where the
catalogue has words for it.
"""

from __future__ import annotations

import json
from pathlib import Path

import pandas as pd
import xarray as xr

from flightdyn.i18n import column, has_message, languages

#: The JSON-LD context of CSVW metadata.
CSVW_CONTEXT = "http://www.w3.org/ns/csvw"


def labels(name: str) -> dict[str, str]:
    """``{lang: words}`` of the data identifier ``name`` in every language whose catalogue has them
    (``columns.<name>``); empty when the identifier has no words (a coordinate such as ``time``)."""
    return {lang: column(name, lang) for lang in languages() if has_message(f"columns.{name}", lang)}


def csv_metadata(file_name: str, frame: pd.DataFrame) -> dict:
    """The CSVW metadata of ``frame`` written as ``file_name``: one entry per column, its header
    (``titles``), its type and its words (``rdfs:label``, a language map).

    Examples
    --------
    >>> doc = csv_metadata("v4.csv", pd.DataFrame({"ph_period_a4_s": [98.2], "note": ["x"]}))
    >>> doc["tableSchema"]["columns"][0]["rdfs:label"]["fr"], doc["tableSchema"]["columns"][1]["datatype"]
    ('période de la phugoïde, A4 (s)', 'string')
    """
    columns = []
    for name in frame.columns:
        entry = {"titles": str(name), "datatype": "number" if pd.api.types.is_numeric_dtype(frame[name]) else "string"}
        words = labels(str(name))
        if words:
            entry["rdfs:label"] = words
        columns.append(entry)
    return {"@context": CSVW_CONTEXT, "url": file_name, "tableSchema": {"columns": columns}}


def labelled(ds: xr.Dataset) -> xr.Dataset:
    """``ds`` with ``label_<lang>`` attributes on each variable and coordinate the catalogue has words for."""
    out = ds.copy()
    for name in list(out.variables):
        for lang, words in labels(str(name)).items():
            out[name].attrs[f"label_{lang}"] = words
    return out


def write_data(study, folder: Path) -> str | None:
    """The data file of ``study`` in ``folder`` (CSV and its metadata, or NetCDF); its name, or None."""
    data = study.data
    if isinstance(data, pd.DataFrame):
        name = f"{study.key}.csv"
        data.to_csv(folder / name, index=False, float_format="%.10g")
        (folder / f"{name}-metadata.json").write_text(
            json.dumps(csv_metadata(name, data), ensure_ascii=False, indent=1) + "\n", encoding="utf-8")
        return name
    if isinstance(data, xr.Dataset):
        from flightdyn.analysis.grid import netcdf_bytes, to_netcdf_ready

        name = f"{study.key}.nc"
        (folder / name).write_bytes(netcdf_bytes(to_netcdf_ready(labelled(data))))  # in memory: HDF5 never meets a full disk
        return name
    return None
