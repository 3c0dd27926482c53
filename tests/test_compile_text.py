"""`pipeline.compile_text`, the in-memory entry point every face calls (docs/architecture.md §1)."""

from avdt_compiler.options import Options
from avdt_compiler.pipeline import Context, compile_text


def test_bytes_are_decoded_by_the_input_rules_and_compiled_in_memory():
    result = compile_text("mem.scene", b"\xef\xbb\xbftable\r\nbowl on   table\r\n", "scene", ["dsl", "json"])
    assert not result.failed and result.outputs["dsl"] == b"table\nbowl  on table\n"
    assert [o.id for o in result.ir.objects] == ["table", "bowl"] and b'"version": 1' in result.outputs["json"]
    assert result.source.name == "mem.scene" and result.layout is None  # no stage format: no layout


def test_undecodable_bytes_give_no_source_and_a_positioned_error():
    result = compile_text("bad.scene", b"table\nbowl \xff on table\n", "scene", ["dsl"])
    assert result.failed and result.source is None and result.outputs == {}
    (diag,) = result.sinks[0].items
    assert diag.code == "invalid-utf8" and diag.span.start == 11


def test_plugin_problems_are_reported_once_where_asked():
    ctx = Context()
    ctx.registry.problems.append("relation plugin 'facing' failed to load: boom")
    first = compile_text("a.scene", "table\n", "scene", [], ctx=ctx)
    again = compile_text("b.scene", "table\n", "scene", [], ctx=ctx, report_plugins=False)
    assert [d.code for s in first.sinks for d in s.items] == ["plugin"]
    assert [d for s in again.sinks for d in s.items] == []


def test_unchecked_compiles_stop_after_the_front_end_and_layout_runs_on_request():
    text = "bowl on tabel\n"
    assert compile_text("f.scene", text, "scene", ["dsl"]).failed
    unchecked = compile_text("f.scene", text, "scene", ["dsl"], checked=False)
    assert not unchecked.failed and unchecked.outputs["dsl"] == b"bowl  on tabel\n"
    staged = compile_text("g.scene", "table\nbowl on table\n", "scene", [], layout=True, options=Options(physics=False))
    assert staged.layout is not None and {p.instance.noun for p in staged.layout.placed} == {"table", "bowl"}


def test_a_lone_cr_ends_a_line_as_lf_does():
    result = compile_text("mac.scene", b"table\rbowl on table\r", "scene", ["dsl"])
    assert not result.failed and result.outputs["dsl"] == b"table\nbowl  on table\n"


def test_utf16_with_a_byte_order_mark_is_read_with_a_positioned_warning():
    for data in ("table\nbowl on table\n".encode("utf-16"), b"\xfe\xff" + "table\nbowl on table\n".encode("utf-16-be")):
        result = compile_text("notepad.scene", data, "scene", ["dsl"])
        assert not result.failed and result.outputs["dsl"] == b"table\nbowl  on table\n"
        (diag,) = result.sinks[0].items
        assert diag.code == "utf16-input" and diag.severity.value == "warning" and diag.span.start == 0


def test_utf16_without_a_byte_order_mark_is_an_error_that_says_so():
    result = compile_text("nobom.scene", "table\n".encode("utf-16-le"), "scene", ["dsl"])
    assert result.failed and result.outputs == {}
    (diag,) = result.sinks[0].items
    assert diag.code == "binary-input" and "UTF-16" in diag.message and diag.span.start == 1
    result = compile_text("bin.scene", b"\x00\x01\x02\x03table", "scene", ["dsl"])
    assert "UTF-16" not in result.sinks[0].items[0].message
