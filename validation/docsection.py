"""The generated sections of docs/validation.md: a block of lines between the markers
'<!-- NAME:begin ...' and '<!-- NAME:end -->' (the block holds both), replaced in place, or
appended under its heading when the markers are not there yet."""
import os

DOC = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "docs", "validation.md")


def write_section(name, heading, lines, path=DOC):
    s = open(path).read()
    block = "\n".join(lines) + "\n"
    b0, b1 = "<!-- %s:begin" % name, "<!-- %s:end -->" % name
    if b0 in s and b1 in s:
        i = s.index(b0)
        j = s.index(b1) + len(b1) + 1
        s = s[:i] + block + s[j:]
    else:
        s = s.rstrip("\n") + "\n\n## %s\n\n" % heading + block
    open(path, "w").write(s)
