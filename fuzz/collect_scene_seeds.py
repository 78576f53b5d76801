#!/usr/bin/env python3
"""Collects the scene fuzzer's seed corpus (fuzz/corpus/scene) from the project's own scenes.

Seeds: docs/examples/*.json, tests/cli/data/*.json, and every raw
string literal in the scene tests that is a whole JSON scene, or a group entry that the test's
wrapper (scene_with_groups, box_with_group) turns into one. Identical seeds are written once.
The embedded default scene is left out: its 25 000 random-fill spheres take seconds to place
with the sanitizers (-timeout is 10 s), and tests/cli/data/small_scene.json has its shape.
Seeds named hand_*.json are written by hand (scenes small enough for a checkpoint seed) and kept.
It also writes the dictionary fuzz/dictionaries/scene.dict: every quoted name in the seeds and
in the readers' key lists (check_keys), and JSON's own tokens.
Run from the repository root: python3 fuzz/collect_scene_seeds.py
"""
import hashlib
import json
import pathlib
import re

ROOT = pathlib.Path(__file__).resolve().parent.parent
OUT = ROOT / "fuzz" / "corpus" / "scene"
DICT = ROOT / "fuzz" / "dictionaries" / "scene.dict"
READERS = ["libcompute/simulators/scene", "libcompute/simulators/dem",
           "libcompute/simulators/sph", "libcompute/simulators/labsphere"]
NAME = re.compile(r'"([A-Za-z_][A-Za-z0-9_]*)"')
JSON_TOKENS = ["{", "}", "[", "]", ":", ",", "true", "false", "null", "-1", "0", "1e400",
               "1e-400", "0.5", "-0", "4294967296", "18446744073709551616", r"\u0000"]
RAW = re.compile(r'R"([^(\s]*)\((.*?)\)\1"', re.S)
TESTS = ["tests/simulators/scene/scene_test.cpp", "tests/simulators/scene/json_reader_test.cpp",
         "tests/simulators/dem/dem_scene_test.cpp", "tests/simulators/sph/sph_scene_test.cpp",
         "tests/simulators/labsphere/labsphere_scene_test.cpp",
         "tests/simulators/particle/particle_simulator_test.cpp",
         "tests/simulators/dem/dem_fast_step_test.cpp"]
WRAPPERS = {"scene_with_groups": "GROUPS", "box_with_group": "GROUP"}


def is_json(text):
    try:
        json.loads(text)
        return True
    except ValueError:
        return False


def wrappers_of(source):
    """The wrapper templates a test file defines: name -> (template, placeholder)."""
    found = {}
    for name, placeholder in WRAPPERS.items():
        start = source.find("std::string " + name + "(")
        if start >= 0:
            found[name] = (RAW.search(source, start).group(2), placeholder)
    return found


def seeds():
    for path in sorted((ROOT / "docs" / "examples").glob("*.json")):
        yield "example_" + path.stem, path.read_text()
    for path in sorted((ROOT / "tests" / "cli" / "data").glob("*.json")):
        yield "cli_" + path.stem, path.read_text()
    for test in TESTS:
        source = (ROOT / test).read_text()
        stem = pathlib.Path(test).stem
        templates = wrappers_of(source)
        for index, match in enumerate(RAW.finditer(source)):
            text = match.group(2)
            if text.lstrip().startswith("{") and is_json(text) and ('"version"' in text):
                yield f"{stem}_{index:02d}", text
                continue
            for template, placeholder in templates.values():
                candidate = template.replace(placeholder, text, 1)
                if placeholder in template and is_json(candidate):
                    yield f"{stem}_{index:02d}", candidate
                    break


def main():
    OUT.mkdir(parents=True, exist_ok=True)
    for old in OUT.glob("*.json"):
        if not old.name.startswith("hand_"):
            old.unlink()
    written = set()
    for name, text in seeds():
        digest = hashlib.sha1(text.encode()).hexdigest()
        if digest not in written:
            written.add(digest)
            (OUT / (name + ".json")).write_text(text)
    print(f"{len(written)} seeds in {OUT.relative_to(ROOT)}")
    write_dictionary()


def write_dictionary():
    names = set()
    for seed in OUT.glob("*.json"):
        names.update(NAME.findall(seed.read_text()))
    for folder in READERS:
        for source in (ROOT / folder).glob("*.cpp"):
            for keys in re.findall(r"check_keys\(\{(.*?)\}", source.read_text(), re.S):
                names.update(NAME.findall(keys))
    DICT.parent.mkdir(parents=True, exist_ok=True)
    with DICT.open("w") as out:
        out.write("# libFuzzer dictionary for fuzz_scene, written by fuzz/collect_scene_seeds.py\n")
        for token in JSON_TOKENS:
            out.write('"' + token.replace("\\", "\\\\").replace('"', '\\"') + '"\n')
        for name in sorted(names):
            out.write(f'"\\"{name}\\""\n')
    print(f"{len(JSON_TOKENS) + len(names)} tokens in {DICT.relative_to(ROOT)}")


if __name__ == "__main__":
    main()
