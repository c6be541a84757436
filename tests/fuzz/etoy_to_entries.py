#!/usr/bin/env python3
"""Turns a .etoy project (zip) into the entry form of the .etoy fuzz target (fuzz_project_reader.cpp):
each entry introduced by b"\\0ETOY-ENTRY <name>\\n", document.json first. The fuzzer mutates the
entries themselves (JSON, mesh and anchor buffers) instead of bytes the zip's CRCs would refuse.
usage: etoy_to_entries.py IN.etoy OUT"""
import sys
import zipfile

with zipfile.ZipFile(sys.argv[1]) as z:
    names = sorted(z.namelist(), key=lambda n: (n != "document.json", n))
    out = b"".join(b"\0ETOY-ENTRY " + n.encode() + b"\n" + z.read(n) for n in names)
open(sys.argv[2], "wb").write(out)
