"""Checks of the pipeline's configuration (config/config.yaml), each mistake one line.

The Snakefile calls :func:`config_error` on whatever reading or validating the config
raised; :mod:`wingstore.study` then checks every study point by point.

Examples
--------
>>> from jsonschema import Draft202012Validator
>>> schema = {"type": "object", "properties": {"chunk_size": {"type": "integer",
...           "minimum": 1}}, "additionalProperties": False}
>>> error = next(Draft202012Validator(schema).iter_errors({"chunk_size": 0}))
>>> schema_error_line(error)
'chunk_size = 0: must be an integer >= 1'
"""

from __future__ import annotations

import difflib
from collections.abc import Iterable
from pathlib import Path

from jsonschema import ValidationError

from . import figures, table1
from .case import CaseError, read_yaml
from .study import Study

__all__ = ["check_files", "check_outputs", "config_error", "schema_error_line"]


def schema_error_line(error: ValidationError) -> str:
    """One line for a violation of config/schema.yaml: key path, value, what is allowed."""
    where = ""
    for part in error.absolute_path:
        where += f"[{part}]" if isinstance(part, int) else (f".{part}" if where else str(part))
    schema, value = error.schema, error.instance
    below = f"{where}." if where else ""
    shown = repr(value) if len(repr(value)) <= 60 else repr(value)[:57] + "..."
    if "propertyNames" in error.relative_schema_path:  # the key itself is the problem
        return f"{below}{value}: not a valid name; {schema['description']}"
    if error.validator == "additionalProperties":
        allowed = list(schema.get("properties", {}))
        key = next(k for k in value if k not in allowed)
        close = difflib.get_close_matches(str(key), allowed, n=1)
        hint = f" (did you mean {close[0]!r}?)" if close else ""
        return f"{below}{key}: unknown key{hint}; allowed: {', '.join(allowed)}"
    if error.validator == "required":
        key = next(k for k in schema["required"] if k not in value)
        return (f"{below}{key}: required key is missing (required in {where or 'the config'}: "
                f"{', '.join(schema['required'])})")
    if error.validator == "enum":
        return f"{where} = {shown}: must be one of {', '.join(map(str, schema['enum']))}"
    kind = {"integer": "an integer", "string": "a string", "object": "a mapping"}.get(
        schema.get("type"), str(schema.get("type", "valid")))
    if "minimum" in schema:
        kind += f" >= {schema['minimum']}"
    if schema.get("type") == "object" and schema.get("properties"):
        kind += f" with keys {', '.join(schema['properties'])}"
    elif schema.get("type") == "object" and "description" in schema:
        kind += f" ({schema['description']})"
    return f"{where or 'config'} = {shown}: must be {kind}"


def check_files(paths: Iterable[str | Path]) -> None:
    """Read every config file with wingstore's YAML reader: Snakemake's keeps the last of
    a key given twice (two studies of one name) and names no line for a syntax error."""
    for path in paths:
        content = read_yaml(path, "config file")
        if not isinstance(content, dict):
            raise CaseError(f"{path}: must be a mapping with keys chunk_size, studies, "
                            "figures")


def check_outputs(figure_ids: Iterable[str], studies: dict[str, Study]) -> None:
    """Every configured figure exists, and every study it (or Table 1) reads is configured
    with the analysis it draws: found here, not after every solve job has run."""
    needs = {"Table 1": table1.STUDY_ANALYSES}
    for figure in figure_ids:
        if figure not in figures.FIGURES:
            raise CaseError(f"figures.{figure}: unknown figure; allowed: "
                            f"{', '.join(figures.FIGURES)}")
        needs[f"figures.{figure}"] = {s: figures.STUDY_ANALYSES[s]
                                      for s in figures.FIGURES[figure][0]}
    for who, wanted in needs.items():
        for name, analysis in wanted.items():
            if name not in studies:
                raise CaseError(f"{who}: needs the study {name} (analysis {analysis})")
            if studies[name].analysis != analysis:
                raise CaseError(f"studies.{name}.analysis = {studies[name].analysis!r}: "
                                f"{who} draws it, so it must be {analysis!r}")


def config_error(exc: Exception) -> str:
    """The one-line message for a mistake found while reading or validating the config;
    anything that is not a user mistake is raised again."""
    if isinstance(exc, CaseError):
        return str(exc)
    if isinstance(exc.__context__, ValidationError):  # snakemake's validate() wraps it
        return schema_error_line(exc.__context__)
    raise exc
