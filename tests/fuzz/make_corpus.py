#!/usr/bin/env python3
"""Writes the hand-made reproducers of corpus/scenario/ and corpus/set/ (the seeds libFuzzer
starts from and the replay test feeds on every CTest run). Run from anywhere; it rewrites only
the files it names, so inputs the fuzzer found and that were added by hand stay. Each is small:
the multi-megabyte cases live in the scenario tests, which generate them.
corpus/*/found/ holds inputs the fuzzers generated that reach code the seeds do not (kept by
libFuzzer's -merge=1), as they are."""
import json
import pathlib
import shutil

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent.parent
SCENARIOS = HERE / "corpus" / "scenario"
SETS = HERE / "corpus" / "set"
PAPER = (ROOT / "scenarios" / "paper-2010.msts.json").read_text()


def write(folder, name, data):
    folder.mkdir(parents=True, exist_ok=True)
    (folder / name).write_bytes(data.encode() if isinstance(data, str) else data)


def paper_with(**changes):
    """The paper's scenario with top-level keys replaced (dict values merge one level deep)."""
    doc = json.loads(PAPER)
    for key, value in changes.items():
        if isinstance(value, dict) and isinstance(doc.get(key), dict):
            doc[key].update(value)
        else:
            doc[key] = value
    return json.dumps(doc, indent=1)


def main():
    for f in sorted((ROOT / "scenarios").glob("*.msts.json")):
        shutil.copyfile(f, SCENARIOS / f.name)

    s = SCENARIOS
    write(s, "empty.json", b"")
    write(s, "whitespace.json", b" \n\t\r ")
    write(s, "bom-paper.json", b"\xef\xbb\xbf" + PAPER.encode())
    write(s, "bom-only.json", b"\xef\xbb\xbf")
    write(s, "not-object-array.json", "[1, 2, 3]")
    write(s, "not-object-string.json", '"msts-scenario"')
    write(s, "not-object-null.json", "null")
    for cut in (1, 2, 40, 200, 421, 700, len(PAPER) // 2, len(PAPER) - 2):
        write(s, f"truncated-{cut}.json", PAPER[:cut])
    write(s, "truncated-escape.json", '{"format": "msts-\\u00')
    write(s, "truncated-number.json", '{"format": "msts-scenario", "version": 1e')
    write(s, "trailing-garbage.json", PAPER + "}")
    write(s, "two-documents.json", PAPER + PAPER)
    write(s, "duplicate-key.json", PAPER.replace('"seed": 1,', '"seed": 1,\n  "seed": 2,'))
    write(s, "duplicate-key-nested.json",
          PAPER.replace('"step_s": 1.0,', '"step_s": 1.0, "step_s": 2.0,'))
    write(s, "deep-nesting-array.json", '{"description": ' + "[" * 2000 + "]" * 2000 + "}")
    write(s, "deep-nesting-object.json", '{"a":' * 2000 + "1" + "}" * 2000)
    write(s, "deep-nesting-unclosed.json", "[" * 20000)
    write(s, "huge-numbers.json", PAPER.replace('"seed": 1', '"seed": 1e400')
          .replace('"duration_s": 1500', '"duration_s": -1e400')
          .replace('"noise_temperature_k": 290', '"noise_temperature_k": 1e-400'))
    write(s, "huge-integer-digits.json", PAPER.replace('"seed": 1', '"seed": ' + "9" * 400))
    write(s, "huge-exponent.json", PAPER.replace('"seed": 1', '"seed": 1e99999999999999999999'))
    write(s, "seed-2p53.json", PAPER.replace('"seed": 1', '"seed": 9007199254740993'))
    for token in ("NaN", "nan", "Infinity", "-Infinity", "inf", "0x10", "+1", ".5", "01", "1.", "-", "1e", "--1"):
        safe = token.replace("+", "plus").replace("-", "minus").replace(".", "dot")
        write(s, f"token-{safe}.json", PAPER.replace('"gain_db": 40', '"gain_db": ' + token))
    write(s, "long-unknown-key.json", PAPER.replace('"seed": 1,', '"' + "k" * 100_000 + '": 1, "seed": 1,'))
    write(s, "long-string-value.json", PAPER.replace('"name": "paper-2010"', '"name": "' + "n" * 100_000 + '"'))
    write(s, "array-100k.json", PAPER.replace('"position_m": [0, 0]', '"position_m": [' + ",".join(["0"] * 100_000) + "]"))
    write(s, "receivers-at-one-spot.json", PAPER.replace('"position_m": [10000, 20000]', '"position_m": [10000, 10000]'))
    write(s, "receiver-on-transmitter.json", PAPER.replace('"position_m": [10000, 20000]', '"position_m": [0, 0]'))
    write(s, "target-on-receiver.json", PAPER.replace('"position_m": [0, 50000]', '"position_m": [10000, 10000]'))
    write(s, "huge-initial-covariance.json", paper_with(filter={"initial_covariance": [1e300, 1e300, 1e300, 1e300]}))
    write(s, "max-initial-covariance.json",
          paper_with(filter={"initial_covariance": [1.7976931348623157e308] * 4}))
    write(s, "tiny-initial-covariance.json", paper_with(filter={"initial_covariance": [5e-324] * 4}))
    write(s, "huge-process-noise.json", paper_with(filter={"process_noise": [1e308] * 4}))
    write(s, "one-target-minimal.json", json.dumps({
        "format": "msts-scenario", "version": 1,
        "transmitters": [{"name": "T", "position_m": [0, 0]}],
        "receivers": [{"name": "R", "position_m": [1000, 0]}],
        "targets": [{"name": "X", "position_m": [0, 5000]}]}))
    write(s, "limits-at-bounds.json", paper_with(
        time={"step_s": 60, "duration_s": 60_000_000}, seed=9007199254740991,
        policy={"grid_points": 721, "solver": "quasi-newton", "mia_samples": 1000}))
    write(s, "grid-too-large.json", paper_with(policy={"grid_points": 721, "solver": "grid"}))
    write(s, "steps-too-many.json", paper_with(time={"step_s": 1e-300, "duration_s": 1e300}))
    write(s, "wrong-types.json", paper_with(seed=True, version="1", time=[], receivers={}, targets="x"))
    write(s, "names-duplicate.json", PAPER.replace('"name": "UAV 2"', '"name": "Base"'))
    write(s, "strings-odd.json", PAPER.replace('"name": "Target"', '"name": "\\u0000\\ud800\\udfff\\uD83D\\uDE00\\t"'))
    write(s, "lone-surrogate.json", PAPER.replace('"name": "Target"', '"name": "\\ud800"'))
    write(s, "invalid-utf8.json", PAPER.encode().replace(b'"name": "Target"', b'"name": "\xff\xfe\xc0\x80"'))
    write(s, "control-char-in-string.json", PAPER.replace('"name": "Target"', '"name": "a\x01b"'))
    write(s, "nul-byte.json", PAPER.encode().replace(b'"seed": 1', b'"seed": 1\x00'))
    # A Monte Carlo shard's run.json given as a scenario (point 7): not a scenario; rejected cleanly.
    shard = {"format": "msts-montecarlo-shard", "version": 1, "program": "msts", "program_version": "0.1.0",
             "seed": 1, "runs": 100000000, "steps": 1500, "block_runs": 64, "policies": ["mia"], "threads": 2,
             "shard": {"index": 0, "count": 1}, "blocks": [0, 1, 2],
             "scenario": json.loads(PAPER), "wall_time_s": 1.5}
    write(s, "shard-run-runs-1e8.json", json.dumps(shard, indent=1))
    shard["runs"] = 1e9
    write(s, "shard-run-runs-1e9.json", json.dumps(shard, indent=1))

    t = SETS
    sets = {
        "standoff": "policy.standoff_m=2000",
        "speed-bracketed": "receivers[0].speed_mps=90",
        "speed-dotted": "receivers.1.speed_mps=5\nreceivers[1].mobile=true",
        "policy-name": "policy.name=mii\npolicy.solver=grid\npolicy.grid_points=11",
        "string-value": "description=plain words, not JSON",
        "json-string-value": 'name="quoted"',
        "object-value": 'transmitters[0]={"name": "X", "position_m": [1, 2]}',
        "array-value": "filter.initial_covariance=[1e300, 1e300, 1e300, 1e300]",
        "replace-receivers": 'receivers=[{"name": "R", "position_m": [5, 5]}]',
        "empty-receivers": "receivers=[]",
        "unknown-key": "unknown.key=1",
        "unknown-nested-key": "policy.standof_m=2000",
        "deep-index": "receivers[999999999].speed_mps=1",
        "ten-digit-index": "receivers[9999999999].speed_mps=1",
        "dotted-long-index": "receivers.999999999999.speed_mps=1",
        "negative-index": "receivers.-1.x=2",
        "leading-zeros-index": "receivers[000000001].speed_mps=3",
        "index-past-end": 'receivers[2]={"name": "UAV 3", "position_m": [0, 0]}',
        "index-on-object": "policy[0]=1",
        "index-on-scalar": "seed[0]=1\nseed.x=1",
        "index-twice": "receivers[0][0]=1",
        "huge-value": "receivers[0].speed_mps=1e400",
        "huge-seed": "seed=9007199254740993",
        "huge-digits": "seed=" + "9" * 1000,
        "nan-value": "receivers[0].speed_mps=NaN\nreceivers[1].speed_mps=Infinity",
        "empty-value": "seed=",
        "empty-key": "=1",
        "empty-everything": "=",
        "no-equals": "noequals",
        "empty-input": "",
        "empty-lines": "\n\n\n",
        "empty-segments": "a..b=1\na.=1\n[0]=1\n.a=1",
        "malformed-brackets": "receivers[=1\nreceivers[]=1\nreceivers[x]=1\nreceivers[1=1\nreceivers]1[=1",
        "replace-section-with-scalar": "policy=mii",
        "create-section": "metrics.new.deep.key=1",
        "many-equals": "description=a=b=c",
        "duplicate-name": 'receivers[0].name="UAV 2"',
        "null-value": "receivers[0].speed_mps=null\ntargets=null",
        "bool-value": "seed=true\nreceivers[0].mobile=false",
        "long-key": "k" * 20_000 + "=1",
        "long-value": "description=" + "d" * 20_000,
        "nul-in-value": "description=a\x00b",
        "later-wins": "seed=5\nseed=6\nseed=7",
        "json-trailing": "seed=1 2\nseed=[1]\nseed={}",
        "time-extremes": "time.step_s=1e-300\ntime.duration_s=1e300",
        "nine-lines": "\n".join(f"seed={i}" for i in range(9)),
    }
    for name, text in sets.items():
        write(t, name + ".txt", text)


if __name__ == "__main__":
    main()
