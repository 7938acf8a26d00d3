"""The documentation's Python runs as written, and its relative links lead somewhere.

Every ```python block of README.md and docs/*.md is executed, in file order, each in a fresh namespace
with the working directory at the repository root (the blocks' paths, e.g. data/planes/input, are
relative to it). A failure names the file and the line where the block starts; tracebacks point at
the file's own line numbers. A block that cannot run from the repository root on purpose is preceded
by an HTML comment `<!-- not-tested: reason -->` (blank lines may separate the two); it is skipped with
that reason, but its syntax is still checked. Use that sparingly: a block a reader can copy should run.

Every relative link and image of README.md, CONTRIBUTING.md, docs/*.md and the READMEs under plugins/
and data/ must name an existing file inside the repository, and a #fragment must name a heading of
the target (GitHub's anchors). These tests read only the source tree; the link test needs no plucker.
"""

import ast
import pathlib
import re
import traceback
from dataclasses import dataclass

import pytest

from conftest import SOURCE_DIR

ROOT = SOURCE_DIR.resolve()

# ``` or ~~~ (three or more), up to three spaces of indentation, then the info string (its first word
# names the language).
FENCE = re.compile(r"^( {0,3})(`{3,}|~{3,})\s*(\S*)(.*)$")
NOT_TESTED = re.compile(r"^\s*<!--\s*not-tested:\s*(\S.*?)\s*-->\s*$")


def doc_files():
    """The files whose ```python blocks run: README.md and docs/*.md."""
    files = [ROOT / "README.md"] + sorted((ROOT / "docs").glob("*.md"))
    return [f for f in files if f.is_file()]


def link_files():
    """The files whose relative links are checked."""
    files = doc_files() + [ROOT / "CONTRIBUTING.md", ROOT / "data" / "README.md"]
    files += sorted((ROOT / "plugins").glob("*/README.md"))
    return [f for f in files if f.is_file()]


def relative(path):
    return path.relative_to(ROOT).as_posix()


@dataclass
class Block:
    path: pathlib.Path
    line: int  # 1-based line of the opening fence
    source: str
    skip_reason: str = ""

    @property
    def where(self):
        return f"{relative(self.path)}:{self.line}"


def fenced_blocks(lines):
    """(info, opening line index, content lines, closed) of every fenced code block, CommonMark's way:
    a block ends at a fence of the same character, at least as long, with no info string."""
    i = 0
    while i < len(lines):
        match = FENCE.match(lines[i])
        if not match:
            i += 1
            continue
        indent, fence, info = len(match.group(1)), match.group(2), match.group(3)
        if fence[0] == "`" and "`" in match.group(3) + match.group(4):
            i += 1  # not a fence: the info string of a backtick fence may not contain backticks
            continue
        close = re.compile(r"^ {0,3}" + re.escape(fence[0]) + "{" + str(len(fence)) + r",}\s*$")
        j = i + 1
        while j < len(lines) and not close.match(lines[j]):
            j += 1
        content = [line[indent:] if line[:indent].strip() == "" else line.lstrip() for line in lines[i + 1:j]]
        yield info, i, content, j < len(lines)
        i = j + 1


def python_blocks(path):
    lines = path.read_text(encoding="utf-8").splitlines()
    blocks = []
    for info, start, content, closed in fenced_blocks(lines):
        if info.lower() != "python":
            continue
        assert closed, f"{relative(path)}:{start + 1}: the ```python block is never closed"
        before = start - 1
        while before >= 0 and not lines[before].strip():
            before -= 1
        marker = NOT_TESTED.match(lines[before]) if before >= 0 else None
        # Blank lines in front, so that line numbers in tracebacks are the file's.
        source = "\n" * (start + 1) + "\n".join(content) + "\n"
        blocks.append(Block(path, start + 1, source, marker.group(1) if marker else ""))
    return blocks


BLOCKS = [block for path in doc_files() for block in python_blocks(path)]


def test_the_readme_has_a_python_block_that_runs():
    readme = [b for b in BLOCKS if b.path == ROOT / "README.md"]
    assert readme, "README.md has no ```python block (or the extractor no longer finds it)"
    assert any(not b.skip_reason for b in readme), "README.md's Python blocks are all marked not-tested"


@pytest.mark.parametrize("block", BLOCKS, ids=lambda b: b.where)
def test_python_block_parses(block):
    try:
        ast.parse(block.source, filename=relative(block.path))
    except SyntaxError as error:
        pytest.fail(f"{block.where}: the ```python block starting here is not valid Python: {error}", pytrace=False)


@pytest.mark.parametrize("block", BLOCKS, ids=lambda b: b.where)
def test_python_block_runs(block, monkeypatch):
    if block.skip_reason:
        pytest.skip(f"{block.where}: not-tested: {block.skip_reason}")
    monkeypatch.chdir(ROOT)
    code = compile(block.source, relative(block.path), "exec")
    namespace = {"__name__": "__doc_block__"}
    failure = None
    try:
        exec(code, namespace)  # noqa: S102 (the documentation's own code)
    except Exception as error:  # noqa: BLE001 (any failure of the block is the test's failure)
        failure = (f"{block.where}: the ```python block starting here fails with {type(error).__name__}: {error}\n"
                   + "".join(traceback.format_exception(type(error), error, error.__traceback__)))
    if failure:
        pytest.fail(failure, pytrace=False)


# ---------------------------------------------------------------------------------------------------
# Links

# [label](target) and ![alt](target), the target optionally in <...> and followed by a "title".
LINK = re.compile(r"!?\[(?:[^\[\]]|\[[^\[\]]*\])*\]\(\s*(<[^>]*>|[^()\s]+)(?:\s+\"[^\"]*\")?\s*\)")
SCHEME = re.compile(r"^[a-zA-Z][a-zA-Z0-9+.-]*:")


def prose_lines(text, blank_code_spans=True):
    """(line number, line) outside fenced code blocks, with inline code spans replaced by a word."""
    lines = text.splitlines()
    in_code = set()
    for _, start, content, _ in fenced_blocks(lines):
        in_code.update(range(start, start + len(content) + 2))
    for number, line in enumerate(lines, 1):
        if number - 1 not in in_code:
            yield number, re.sub(r"(`+)(?:(?!\1).)+?\1", "code", line) if blank_code_spans else line


def github_anchors(path):
    """The anchors GitHub gives the headings of a Markdown file (lower case, punctuation dropped,
    spaces as hyphens, -1, -2, ... for repeats)."""
    anchors, seen = set(), {}
    for _, line in prose_lines(path.read_text(encoding="utf-8"), blank_code_spans=False):
        match = re.match(r"^ {0,3}#{1,6}\s+(.*?)\s*#*\s*$", line)
        if not match:
            continue
        text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", match.group(1))  # links: their text
        slug = re.sub(r"[^\w\- ]", "", text.lower()).replace(" ", "-")
        count = seen.get(slug, 0)
        seen[slug] = count + 1
        anchors.add(slug if count == 0 else f"{slug}-{count}")
    return anchors


def broken_links(path):
    problems = []
    for number, line in prose_lines(path.read_text(encoding="utf-8")):
        for match in LINK.finditer(line):
            target = match.group(1).strip("<>")
            if SCHEME.match(target):
                continue  # https:, mailto:, ...
            where = f"{relative(path)}:{number}: ({target})"
            file_part, _, fragment = target.partition("#")
            if file_part.startswith("/"):
                problems.append(f"{where}: an absolute path; links are relative to the file")
                continue
            resolved = (path.parent / file_part).resolve() if file_part else path
            try:
                resolved.relative_to(ROOT)
            except ValueError:
                problems.append(f"{where}: leads outside the repository")
                continue
            if not resolved.exists():
                problems.append(f"{where}: no such file")
            elif fragment and resolved.suffix == ".md" and fragment not in github_anchors(resolved):
                problems.append(f"{where}: {relative(resolved)} has no heading with the anchor #{fragment}")
    return problems


@pytest.mark.parametrize("path", link_files(), ids=relative)
def test_relative_links_resolve(path):
    problems = broken_links(path)
    assert not problems, "broken links:\n" + "\n".join(problems)
