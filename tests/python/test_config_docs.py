"""docs/config.md is generated from the validator's schema and must be up to date."""

import importlib.util
from pathlib import Path

import crutchgait

SCRIPT = Path(__file__).parents[2] / "scripts" / "write_config_docs.py"


def _script():
    spec = importlib.util.spec_from_file_location("write_config_docs", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_config_docs_up_to_date():
    script = _script()
    expected = script.render(crutchgait.config_schema())
    assert script.DOC.read_text() == expected, (
        "docs/config.md is stale: run python scripts/write_config_docs.py"
    )


def test_config_docs_name_every_key():
    text = _script().DOC.read_text()
    for key in crutchgait.config_schema():
        section, name = key["path"].rsplit(".", 1)
        assert f"## [{section}]" in text and f"| `{name}` |" in text
