"""Dev tool: run odd input people really write through the whole `avdtc FILE -o OUT` path and flag
what breaks the diagnostics contract (docs/architecture.md §11).

    .venv/bin/python tools/odd_inputs.py [NAME…]        (USDA=1 also builds a .usda per input)

Each input (own sentences: brackets and question marks inside sentences, dashes, slashes, quotes,
approximate and odd counts, markup, control and invisible characters, emoji, UTF-16, CR line
ends, lists, huge lists, very long words, .scene files with the same oddities) runs in this
process through `commands.main` with AVDTC_DEBUG=1, so a bug shows its traceback. Flagged:
TRACEBACK, an exit 1 without an error, an exit 0 with one, a diagnostic without a position
(NOPOS), more than 20 diagnostics printed (FLOOD), an output or a temporary file left after an
error. What each input became (objects ×count | relations) is printed for a reader to judge
silent drops and absurd counts.
"""

import contextlib
import io
import json
import os
import re
import sys
import tempfile
import traceback
from pathlib import Path

os.environ["AVDTC_DEBUG"] = "1"
from avdt_compiler.commands import main  # noqa: E402

OUT = Path(os.environ.get("ODD_OUT") or tempfile.mkdtemp(prefix="avdtc-odd-"))
CASES = []


def case(name, data, ext=".txt"):
    CASES.append((name, data, ext))


T = lambda s: s.encode("utf-8")
case("paren_q", T("A fruit ( an orange ? ) lies on the table.\n"))
case("paren_plain", T("A lamp (a tall one) stands beside the sofa.\n"))
case("paren_sentence", T("There is a desk. (A chair is in front of it.)\n"))
case("brackets", T("A vase [blue] is on the shelf. {A cat} sits under the table.\n"))
case("question", T("Is there a cat on the mat? A dog lies under the table?\n"))
case("emdash", T("A table \u2014 a big oak one \u2014 stands in the room. A cup is on it.\n"))
case("endash", T("A lamp \u2013 tall \u2013 is beside the bed.\n"))
case("dashdash", T("A lamp -- tall -- is beside the bed.\n"))
case("slash", T("A red/white mug is on the desk.\n"))
case("slash_nouns", T("A cup/mug is on the desk. A chair and/or a stool stands by the table.\n"))
case("ellipsis", T("A cat sits on the sofa... A dog lies on the rug\u2026 and a lamp is beside it.\n"))
case("quotes_curly", T("A \u201cbig\u201d table stands in the room. The cat\u2019s bowl is under it.\n"))
case("quotes_straight", T('A "big" table stands in the room. The cat\'s bowl is under it.\n'))
case("single_quotes", T("A \u2018vintage\u2019 lamp is on the table.\n"))
case("around50", T("Around 50 pupils sit in the hall.\n"))
case("about50", T("About 50 chairs are in the room.\n"))
case("range_hyphen", T("20-30 people stand in front of the stage.\n"))
case("range_to", T("20 to 30 chairs stand in the room.\n"))
case("range_endash", T("3\u20135 apples are in the bowl.\n"))
case("thousand", T("1,000 birds sit on the tree.\n"))
case("thousand_plain", T("1000 birds sit on the tree.\n"))
case("million", T("A million stars are above the house.\n"))
case("huge", T("99999999999999999999 apples are on the table.\n"))
case("dozen_or_so", T("A dozen or so apples are in the bowl.\n"))
case("half_pizza", T("Half a pizza is on the plate.\n"))
case("fraction", T("1/2 of a cake is on the table. A 3/4 full glass is beside it.\n"))
case("decimal", T("2.5 apples are on the plate.\n"))
case("zero", T("0 apples are on the plate. No chairs are in the room.\n"))
case("negative", T("-3 apples are on the plate.\n"))
case("units", T("A 2 m tall lamp stands beside a 50cm wide table.\n"))
case("units2", T('A 6-foot sofa is against the wall. A 10" plate is on the table.\n'))
case("emoji", T("A cat \U0001f408 sits on the mat \U0001f600. A \U0001f34e is on the table.\n"))
case("unicode_accents", T("A caf\u00e9 table stands by the na\u00efve r\u00e9sum\u00e9 shelf.\n"))
case("cjk", T("\u4e00\u4e2a\u684c\u5b50. A table with a cup on it.\n"))
case(
    "html_entities",
    T("A table &amp; a chair are in the room. A cup&nbsp;is on the table. A &lt;b&gt;lamp&lt;/b&gt; stands.\n"),
)
case("html_tags", T("<p>A table is in the room.</p><br/><b>A cup</b> is on the table.\n"))
case("tabs", T("A table\tis in the room.\n\tA cup is\ton the table.\n"))
case("crlf", T("A table is in the room.\r\nA cup is on the table.\r\n"))
case("cr_only", T("A table is in the room.\rA cup is on the table.\r"))
case("bom", b"\xef\xbb\xbf" + T("A table is in the room. A cup is on the table.\n"))
case("utf16le", "A table is in the room. A cup is on the table.\n".encode("utf-16"))
case("utf16be", b"\xfe\xff" + "A table is in the room.\n".encode("utf-16-be"))
case("utf16_nobom", "A table is in the room.\n".encode("utf-16-le"))
case("latin1", "A caf\u00e9 table is in the room.\n".encode("latin-1"))
case("punct_only", T("... !!! ??? ,,, ;;; --- ()[]{}\n"))
case("empty", b"")
case("spaces", T("   \n\n\t \n"))
case("one_word", T("table\n"))
case(
    "long_list", T("On the table are " + ", ".join(["a cup", "a plate", "a fork", "a knife", "a spoon"] * 100) + ".\n")
)
case("long_word", T("A " + "x" * 5000 + " is on the table.\n"))
case("long_word2", T("A supercalifragilisticexpialidociousthingamajig is on the table.\n"))
case("repeated", T("A cup is on the table. " * 200 + "\n"))
case("all_caps", T("A RED CUP IS ON THE TABLE. A CHAIR STANDS BESIDE THE TABLE.\n"))
case("mixed_case", T("a Red cUp Is On tHe TaBle.\n"))
case("md_bullets", T("- a table\n- a chair beside it\n- a lamp on the table\n"))
case("md_stars", T("* a table\n* a chair beside it\n"))
case("numbered", T("1. a table\n2. a chair on it\n3. two cups on the table\n"))
case("numbered_paren", T("1) a table\n2) a chair beside it\n"))
case("md_heading", T("# My room\n\nA table is in the room. **A cup** is on the _table_.\n"))
case("nbsp", T("A\u00a0table is in the room. A cup\u2009is on the table.\n"))
case("zwsp", T("A ta\u200bble is in the room. A cup is on the table.\u200b\n"))
case("combining", T("A cafe\u0301 table is in the room.\n"))
case("rtl", T("A table \u202eis in the room.\n"))
case("ctrl", T("A table\x07 is in the room.\x1b[31m A cup is on it.\n"))
case("semicolons", T("A table; a chair; a lamp on the table; a cup under the chair.\n"))
case("colon", T("In the room: a table, a chair and a lamp.\n"))
case("no_period", T("a table with a cup on it"))
case("apostrophe_s", T("The children's toys are on the floor. Tom's bike is next to the tree.\n"))
case("contractions", T("There's a cup on the table. It's next to a plate. There aren't any chairs.\n"))
case("numbers_words", T("Twenty-five chairs stand in the hall. Three hundred apples are in the box.\n"))
case("percent", T("50% of the chairs are red. A 100% cotton towel is on the rack.\n"))
case("url", T("A table (see http://example.com/a?b=c) is in the room.\n"))
case("email", T("A table is in the room, ask me@example.com.\n"))
case("hashtags", T("A cat #cute is on the sofa @home.\n"))
case("x_times", T("3x apples are on the table. A cup x2 is on the desk.\n"))
case("approx_tilde", T("~20 chairs stand in the hall.\n"))
case("plus", T("10+ people are in the room.\n"))
case("ordinal_num", T("The 2nd chair is beside the 1st chair. There are 3 chairs.\n"))
case("dollar", T("A $5 lamp is on the table.\n"))
case("degree", T("A lamp tilted 45\u00b0 is on the table.\n"))
case("many_sentences_one_line", T(" ".join(f"A cup is on table number {i}." for i in range(50)) + "\n"))
case("dots_numbers", T("1.5 m from the wall stands a chair.\n"))
case("time", T("At 5 o'clock a cat sits on the mat.\n"))
case("ampersand", T("A table & chair are in the room. A cup & saucer is on the table.\n"))
case("parens_nested", T("A lamp ((very) tall) is beside the bed.\n"))
case("unbalanced", T("A lamp (tall is beside the bed. A cup) is on the table.\n"))
case("question_only", T("What is on the table?\n"))
case("exclaim", T("Wow! A huge cake is on the table!!!\n"))
case("interrobang", T("A cat?! On the table?!\n"))
# scene files
S = lambda s: s.encode("utf-8")
case("scene_ok", S("table\ncup  on table\n"), ".scene")
case("scene_bom", b"\xef\xbb\xbf" + S("table\ncup  on table\n"), ".scene")
case("scene_crlf", S("table\r\ncup  on table\r\n"), ".scene")
case("scene_tabs", S("table\ncup\ton\ttable\n"), ".scene")
case("scene_emoji", S("table\ncup on table  # \U0001f600\n\U0001f600 on table\n"), ".scene")
case("scene_unicode_id", S("t\u00e4ble\ncup on t\u00e4ble\n"), ".scene")
case("scene_punct", S("!!! ??? ...\n"), ".scene")
case("scene_paren", S("table\ncup on (table)\n"), ".scene")
case("scene_count_huge", S("table\ncup x99999999999999999999 on table\n"), ".scene")
case("scene_utf16", "table\ncup on table\n".encode("utf-16"), ".scene")
case("scene_long_id", S("t" * 5000 + "\ncup on " + "t" * 5000 + "\n"), ".scene")
case("scene_cr_only", S("table\rcup on table\r"), ".scene")
case("scene_nbsp", S("table\ncup\u00a0on table\n"), ".scene")
case("scene_quotes", S("table\ncup on table color \u201cred\u201d\n"), ".scene")
case("scene_zwsp", S("table\u200b\ncup on table\n"), ".scene")
case("scene_ctrl", S("table\x07\ncup on table\n"), ".scene")

case("sq_adj", T("A \u2018vintage\u2019 lamp is on the table. A 'rustic' chair stands by it.\n"))
case("dq_adj", T('A \u201cmodern\u201d sofa is by the wall. A "fancy" vase is on the shelf.\n'))
case("url2", T("A table (see http://example.com/a?b=c) is in the room. A lamp, www.ikea.com, is on it.\n"))
case("email2", T("A desk is by the window, write to me@example.com.\n"))
case("hashtag", T("A cat #cute is on the sofa. A dog @home lies on the rug.\n"))
case("xcount", T("A cup x2 is on the desk. 3x plates are on the table.\n"))
case("oclock", T("At 5 o'clock a cat sits on the mat.\n"))
case("mixed", T("a Red cUp Is On tHe TaBle. tHE lAMP sTANDS bY tHE sOFA.\n"))
case("caps_sent", T("THERE IS A TABLE IN THE KITCHEN. A CUP IS ON IT. TWO CHAIRS STAND BESIDE IT.\n"))
case("dist", T("1.5 m from the wall stands a chair. A lamp stands 2 metres from the sofa.\n"))
case("units_attr", T("A 2 m tall lamp stands beside a 50cm wide table. The sofa is 3 metres long.\n"))
case("longword", T("A " + "x" * 5000 + " is on the table.\n"))
case(
    "list500",
    T(
        "On the long table are "
        + ", ".join(
            f"a {w}" for w in (["cup", "plate", "fork", "knife", "spoon", "bowl", "glass", "mug", "jar", "bottle"] * 50)
        )
        + ".\n"
    ),
)
case(
    "list500b",
    T(
        "The shelf holds "
        + ", ".join(
            f"{n} {w}"
            for n in range(2, 52)
            for w in ["cups", "plates", "books", "jars", "boxes", "vases", "bowls", "mugs", "candles", "bottles"]
        )
        + ".\n"
    ),
)
case("ellipsis_mid", T("A cat... sits on the sofa. A dog \u2026 lies on the rug.\n"))
case("slash2", T("A chair/stool stands by the desk. A red/white striped towel is on the rack.\n"))
case("q_inside", T("A lamp (or is it a vase?) is on the table.\n"))
case("nested_q", T("Is the cup on the table? Yes, the cup is on the table.\n"))
case("semicolon_list", T("On the desk: a lamp; a cup; a pen.\n"))
case(
    "numbered_para", T("1. A table stands in the middle.\n2. A chair is in front of it.\n3. A lamp is on the table.\n")
)
case("bullets_unicode", T("\u2022 a table\n\u2022 a chair beside it\n\u2022 a cup on the table\n"))
case("md_check", T("- [ ] a table\n- [x] a chair beside it\n"))
case("md_code", T("A table is in the room. `A cup` is on the table. ```code```\n"))
case("heading_only", T("# Kitchen\n## Notes\n"))
case("tab_table", T("object\trelation\tsupport\ncup\ton\ttable\n"))
case("csv", T("cup,on,table\nlamp,beside,sofa\n"))
case("json_like", T('{"objects": ["cup", "table"]}\n'))
case(
    "html_full",
    T("<!DOCTYPE html><html><head><title>Room</title></head><body><p>A cup is on the table.</p></body></html>\n"),
)
case("many_blank", T("\n\n\n\nA cup is on the table.\n\n\n\n"))
case("only_num", T("42\n"))
case("only_q", T("?\n"))
case("apostrophes", T("The cat\u2019s bed is under the children\u2019s table. The dogs' bowls are beside it.\n"))
case("its_it", T("A box is on the table. Its lid is open. It's red.\n"))
case(
    "fraction_words",
    T("Half a dozen eggs are in the bowl. A third of the shelf is empty. One and a half apples lie on the plate.\n"),
)
case("quarter", T("A quarter of a cake is on the plate.\n"))
case("percent2", T("A 100% wool blanket is on the bed.\n"))
case("ordinal_words", T("There are three chairs. The 2nd chair is beside the 3rd one.\n"))
case("very_long_sentence", T("A cup is on the table " + "and a plate is beside the cup " * 60 + ".\n"))
case("unicode_dash_words", T("A well\u2010known lamp stands on a half\u2011wall.\n"))
case("fullwidth", T("\uff21 table is in the room. A cup is on the table\uff0e\n"))
case("smart_ellipsis_only", T("\u2026\n"))
case("scene_curly", T("table\ncup on table color \u201cred\u201d\n"), ".scene")
case("scene_empty", b"", ".scene")
case("scene_only_comments", T("# nothing\n"), ".scene")
case("scene_english", T("A cup is on the table.\n"), ".scene")
case("scene_emdash", T("table\ncup on table \u2014 red\n"), ".scene")
case("scene_count0", T("table\ncup x0 on table\n"), ".scene")
case("scene_selfrel", T("table on table\n"), ".scene")
case("scene_tab_indent", T("table\n\tcup on table\n"), ".scene")
case("scene_caps", T("TABLE\nCUP ON TABLE\n"), ".scene")
case("scene_md", T("- table\n- cup on table\n"), ".scene")
only = sys.argv[1:]
for name, data, ext in CASES:
    if only and name not in only:
        continue
    for f in OUT.glob(name + ".*"):
        f.unlink()
    inp = OUT / (name + ext)
    inp.write_bytes(data)
    for mode in [["--emit", "json", "-o", str(OUT / (name + ".out.json"))]] + (
        [["-o", str(OUT / (name + ".out.usda"))]] if os.environ.get("USDA") else []
    ):
        err, out = io.StringIO(), io.StringIO()
        tb = None
        with contextlib.redirect_stderr(err), contextlib.redirect_stdout(out):
            try:
                rc = main([str(inp), *mode])
            except SystemExit as e:
                rc = e.code
            except Exception:
                rc = "EXC"
                tb = traceback.format_exc()
        target = Path(mode[-1])
        flags = []
        if tb:
            flags.append("TRACEBACK")
        e = err.getvalue()
        if rc == 1 and "error:" not in e:
            flags.append("EXIT1-NO-ERROR")
        if rc == 0 and re.search(r": error:", e):
            flags.append("EXIT0-WITH-ERROR")
        for line in e.splitlines():
            if (
                re.match(r"^\S+: (warning|error):", line)
                and not re.match(r"^\S+:\d+:\d+: ", line)
                and not line.startswith("avdtc:")
            ):
                flags.append("NOPOS:" + line[:100])
        nd = len(re.findall(r"^\S+: (?:warning|error|note):", e, re.M))
        if nd > 20:
            flags.append(f"FLOOD:{nd}")
        if rc != 0 and target.exists():
            flags.append("OUTPUT-LEFT")
        if list(OUT.glob(f".{target.name}.*")):
            flags.append("TMP-LEFT")
        summary = ""
        if target.suffix == ".json" and target.exists():
            j = json.loads(target.read_text())
            summary = (
                " ".join(f"{o['noun']}x{o['count']}" for o in j["objects"])
                + " | "
                + " ".join(f"{r['dependent']}-{r['relation']}-{','.join(r['supporters'])}" for r in j["relations"])
            )
            if j.get("room"):
                summary = f"room={j['room'].get('kind', j['room'])} " + summary
        print(f"=== {name} {mode[0]}{mode[1]} rc={rc} {' '.join(flags)}")
        if summary:
            print("   ", summary[:400])
        for line in e.splitlines()[:12]:
            print("   ", line[:200])
        if tb:
            print(tb[-2500:])
        sys.stdout.flush()
