#!/bin/sh
# verdict.sh - one verdict, computed once in the core, shown the same way by
# `run` (table and JSON) and by the workbench (`tui --batch`): issue 9's
# cases, the ensemble kinds and their option errors.
set -u
. "$(dirname "$0")/lib/checks.sh"

# codes FILE: the caveat codes of a run --json, space-separated.
codes() { $py -c 'import json,sys; print(" ".join(c["code"] for c in json.load(open(sys.argv[1]))["caveats"]))' "$1"; }

# batch SCRIPT-TEXT: the workbench's printed lines for a script.
batch() { printf '%s\n' "$@" > "$tmp/script"; "$bin" tui --batch "$tmp/script"; }

# Rectangular 1 mm at 2000 N is period-2: called periodic, no chaos word.
periodic="--set defect.shape=rectangular --set defect.length_mm=1 --set load.radial_n=2000"
# shellcheck disable=SC2086
"$bin" run --quiet $periodic > "$tmp/p.txt"
if grep -q "periodic: period-2" "$tmp/p.txt" && ! grep -qi "chaotic\|sensitive" "$tmp/p.txt"
then ok "run: rectangular 1 mm, 2000 N is periodic, no chaos caveat"; else bad "run periodic"; cat "$tmp/p.txt"; fi
# shellcheck disable=SC2086
"$bin" run --json $periodic > "$tmp/p.json"
if [ "$(codes "$tmp/p.json")" = "periodic" ] &&
   $py -c 'import json,sys; r=json.load(open(sys.argv[1])); c=r["caveats"][0]; assert c["period"]==2 and c["severity"]=="info" and r["response"]["class"]=="periodic"' "$tmp/p.json"
then ok "JSON: periodic (period 2), nothing else"; else bad "JSON periodic: $(codes "$tmp/p.json")"; fi
batch "set defect.shape=rectangular" "set defect.length_mm=1" "set load.radial_n=2000" \
	"key r" "wait" "print readouts" > "$tmp/p.batch"
if grep -q "^periodic: period-2" "$tmp/p.batch" && ! grep -qi "chaotic\|sensitive" "$tmp/p.batch"
then ok "tui --batch: the trust line says periodic"; else bad "batch periodic"; cat "$tmp/p.batch"; fi

# A chaotic case the ensemble finds sensitive (rectangular 2 mm, short span).
chaos="--set defect.shape=rectangular --set defect.length_mm=2 --set solver.duration_s=0.2 --set analysis.window_start_s=0.1"
# shellcheck disable=SC2086
"$bin" run --quiet --ensemble 16 $chaos > "$tmp/c.txt"
if grep -q "warning  sensitive: 16 runs" "$tmp/c.txt"; then ok "run: sensitive"; else bad "run sensitive"; fi
# shellcheck disable=SC2086
"$bin" run --json --ensemble 16 $chaos > "$tmp/c.json"
case " $(codes "$tmp/c.json") " in
*" sensitive "*) ok "JSON: sensitive caveat" ;;
*) bad "JSON sensitive: $(codes "$tmp/c.json")" ;;
esac
batch "set defect.shape=rectangular" "set defect.length_mm=2" "set analysis.window_start_s=0.1" \
	"set solver.duration_s=0.2" "key E" "key r" "wait" "wait" "print readouts" \
	"print caveats" > "$tmp/c.batch"
if grep -q "^sensitive" "$tmp/c.batch" && grep -q "warning sensitive: 16 runs" "$tmp/c.batch"
then ok "tui --batch: sensitive on the trust line and in the list"; else bad "batch sensitive"; cat "$tmp/c.batch"; fi

# Teaching mode explains each step with its computed verdict.
batch "key t" "wait 60" "wait 60" "print form" "print helpline" > "$tmp/t.batch"
if grep -q "(verdict: settling, single values mislead)" "$tmp/t.batch" &&
   grep -q "the verdict warns" "$tmp/t.batch" && ! grep -qi "chaotic" "$tmp/t.batch"
then ok "teaching mode: the step's verdict, no rule of thumb"; else bad "teaching mode"; cat "$tmp/t.batch"; fi

# The default case: the window holds a transient; run says how much longer.
"$bin" run --json > "$tmp/d.json"
if [ "$(codes "$tmp/d.json")" = "settling transient_in_window" ] &&
   grep -q "simulate about" "$tmp/d.json"
then ok "default: settling, transient in the window, how much longer"; else bad "default: $(codes "$tmp/d.json")"; fi
# ... and most plausible starts reach the 2.69 um response.
"$bin" run --json --ensemble 16 --ensemble-kind starts > "$tmp/s.json"
if $py - "$tmp/s.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
e = r["ensemble"]
assert e["kind"] == "starts" and len(e["runs"]) == 16
top = e["responses"][0]
assert abs(top["y_ptp"] / 2.686e-6 - 1) < 2e-3 and top["count"] >= 12, top  # 13 of 16
assert "multiple_responses" in [c["code"] for c in r["caveats"]]
assert e["runs"][0]["initial"]["x"] == 1e-6  # member 0 is the scenario's start
assert e["runs"][0]["initial"]["cage"] == 0
cages = [m["initial"]["cage"] for m in e["runs"][1:]]  # within one ball pitch
assert all(0 <= c < 2 * 3.141592653589793 / 7 for c in cages) and len(set(cages)) == 15
PY
then ok "start ensemble: 2.686 um is what most starts reach"; else bad "start ensemble"; fi

# Zero load: no ball in contact, no response class.
"$bin" run --json --set load.radial_n=0 > "$tmp/z.json"
if [ "$(codes "$tmp/z.json")" = "no_contact" ] &&
   $py -c 'import json,sys; r=json.load(open(sys.argv[1])); assert r["response"]["class"]=="none" and r["contact_fraction"]==0' "$tmp/z.json"
then ok "zero load: no_contact and no class"; else bad "zero load: $(codes "$tmp/z.json")"; fi
"$bin" run --quiet --set load.radial_n=0 | grep -q "irregular" && bad "zero load still irregular" ||
	ok "zero load is not called irregular"

# Every member in the JSON.
if "$bin" run --json --ensemble 4 > "$tmp/e4.json" &&
   $py -c 'import json,sys; e=json.load(open(sys.argv[1]))["ensemble"]; assert len(e["runs"])==4 and all("y_ptp" in m["metrics"] for m in e["runs"]) and e["kind"]=="chaos"' "$tmp/e4.json"
then ok "run --ensemble 4 --json: ensemble.runs has 4 entries"; else bad "ensemble.runs"; fi

# analysis.window_start_s = auto: the window starts after the transient.
if "$bin" run --json --set analysis.window_start_s=auto --set solver.duration_s=1.2 > "$tmp/a.json" &&
   $py -c 'import json,sys; r=json.load(open(sys.argv[1])); w=r["window"]; assert w["auto"] and 0.75 < w["start"] < 0.85, w; assert [c["code"] for c in r["caveats"]]==["periodic"]; assert r["scenario"]["analysis"]["window_start_s"] > 0.75' "$tmp/a.json"
then ok "window_start_s=auto analyses the settled part"; else bad "auto window"; fi
# The workbench compares a result with the scenario it was asked for, not
# with the result's resolved auto values: neither stale nor rerun forever.
batch "set analysis.window_start_s=auto" "set solver.duration_s=0.5" "key r" "wait 30" \
	"print status" > "$tmp/auto.batch"
if grep -q "run done" "$tmp/auto.batch" && ! grep -q "settings changed" "$tmp/auto.batch"
then ok "tui: an auto window's result is current"; else bad "tui auto window"; cat "$tmp/auto.batch"; fi
"$bin" info --set analysis.window_start_s=auto | grep -q "^Window   auto" && ok "info shows the auto window" ||
	bad "info auto window"

# The paper's scheme: not converged, stated; measured with --check-convergence.
"$bin" run --json --preset paper --set defect.shape=halfsine > "$tmp/r.json"
"$bin" run --json --check-convergence --preset paper --set defect.shape=halfsine > "$tmp/rc.json"
if $py - "$tmp/r.json" "$tmp/rc.json" <<'PY'
import json, sys
def nc(path):
    return [c for c in json.load(open(path))["caveats"] if c["code"] == "not_converged"][0]
stated, measured = nc(sys.argv[1]), nc(sys.argv[2])
assert stated["measured"] == 0 and "stated" in stated["message"]
assert measured["measured"] == 1 and measured["relative_change"] > 0.01
PY
then ok "not_converged: stated for rk4, measured by --check-convergence"; else bad "not_converged"; fi

# A sweep may vary it; the table says "auto", not the stored -1.
if "$bin" sweep --quiet --vary analysis.window_start_s=auto,0.35 --set solver.duration_s=0.7 > "$tmp/sw.txt" &&
   grep -q "^ *auto " "$tmp/sw.txt" && ! grep -q "^ *-1 " "$tmp/sw.txt"
then ok "sweep rows show the auto window start"; else bad "sweep auto"; cat "$tmp/sw.txt"; fi

# The options' errors.
expect_error "bad --ensemble-kind" 2 "--ensemble-kind lots" "chaos" "starts" -- run --ensemble 4 --ensemble-kind lots
expect_error "--ensemble-kind alone" 2 "needs --ensemble N" -- run --ensemble-kind starts
expect_error "--perturbation with starts" 2 "--perturbation applies to --ensemble-kind chaos" -- \
	run --ensemble 4 --ensemble-kind starts --perturbation 1e-6
expect_error "bad auto word" 2 "analysis.window_start_s" "or auto" -- run --set analysis.window_start_s=late
"$bin" run --help | grep -q "N >= 16 recommended" && ok "run --help advises 16 members" || bad "run --help"

checks_done verdict
