// The replay page's own simulator, run in node without a browser (a stub DOM): for worlds
// with exits and sensitive cells in all four models, the page must find that all its
// steps match tiltlab's embedded trace (unique positions, cell hash, delivered, lost and
// the sensitive-cell flag of every step), and at the end show simulate's `lost` and flag
// exactly the frames after which a particle rests on a sensitive cell.
//   node replay_node_test.mjs TILTLAB WORK_DIR     (exit 0 pass, 1 fail)
import { execFileSync } from "node:child_process";
import fs from "node:fs";
import path from "node:path";
import vm from "node:vm";

const [tiltlab, work] = process.argv.slice(2);
fs.mkdirSync(work, { recursive: true });

function element() {
  const noop = () => {};
  const ctx = new Proxy({}, { get: (t, k) => (k in t ? t[k] : noop), set: (t, k, v) => ((t[k] = v), true) });
  return {
    textContent: "", innerHTML: "", className: "", value: 0, max: 0, width: 10, height: 10,
    style: {}, dataset: {}, addEventListener: noop, append: noop, getContext: () => ctx,
  };
}

function runPage(html) {
  const data = html.match(/<script type="application\/json" id="tilt-data">([\s\S]*?)<\/script>/)[1];
  const code = html.match(/<script>\n([\s\S]*?)<\/script>/)[1];
  const elements = new Map();
  const document = {
    body: { dataset: {} },
    getElementById: (id) => {
      if (id === "tilt-data") return { textContent: data };
      if (!elements.has(id)) elements.set(id, element());
      return elements.get(id);
    },
    createElement: () => element(),
    addEventListener: () => {},
  };
  const timers = [];
  const window = {};
  vm.runInNewContext(code, {
    document, window, setTimeout: (f) => timers.push(f), requestAnimationFrame: () => {}, Math, JSON, Map, Set,
    Int32Array, Uint8Array, String, Number,
  });
  while (timers.length) timers.shift()();
  return { api: window.tiltReplay, elements, document };
}

const cases = [
  { name: "exit-small", world: "#######\n#o...E#\n#.#X#.#\n#o..o.#\n#######\n", plan: "rrruldlu" },
  { name: "exit-merged", world: "######\n#oo.E#\n#o...#\n######\n", plan: "urrrl" },
  { name: "sensitive-slide", world: "#######\n#oX..o#\n#..#..#\n#o...X#\n#######\n", plan: "rdlur" },
  // The browser test's exits case (tests/browser/replay_test.mjs), checked here too.
  { name: "exits-sensitive", world: "#########\n#o.o..o.E\n#.X##.o.#\n#o..o.X.#\n#E....o.#\n#########\n", plan: "rrdlldrul" },
];
const models = [[], ["--model", "maximal"], ["--particles", "large"], ["--particles", "large", "--model", "maximal"]];
let failures = 0, runs = 0, flaggedTotal = 0;
for (const c of cases)
  for (const m of models) {
    const w = path.join(work, c.name + ".tilt");
    fs.writeFileSync(w, c.world);
    const page = path.join(work, c.name + ".html");
    execFileSync(tiltlab, ["replay", w, "--plan", c.plan, "-o", page, ...m]);
    const sim = JSON.parse(execFileSync(tiltlab, ["simulate", w, "--moves", c.plan, "--json", ...m]).toString());
    const { api, elements } = runPage(fs.readFileSync(page, "utf8"));
    const what = c.name + " " + (m.join(" ") || "discrete small");
    runs++;
    const problems = [];
    if (!api.verified) problems.push("page does not verify: " + JSON.stringify(api.mismatch));
    // The flag of every frame against simulate on each prefix.
    const sensitive = new Set();
    c.world.split("\n").forEach((row, y) => [...row].forEach((ch, x) => { if (ch === "X") sensitive.add(x + "," + y); }));
    let flagged = 0;
    for (let k = 1; k <= c.plan.length; k++) {
      api.seek(k);
      const prefix = JSON.parse(execFileSync(tiltlab, ["simulate", w, "--moves", c.plan.slice(0, k), "--json", ...m]).toString());
      const rests = prefix.final.some(([x, y]) => sensitive.has(x + "," + y));
      if (api.lost !== prefix.lost) problems.push(`step ${k}: page lost ${api.lost}, simulate ${prefix.lost}`);
      if (api.onSensitive !== rests) problems.push(`step ${k}: page flag ${api.onSensitive}, simulate ${rests}`);
      if (api.onSensitive !== (elements.get("sensitive-now").className === "v flag")) problems.push(`step ${k}: flag not shown`);
      flagged += rests ? 1 : 0;
    }
    flaggedTotal += flagged;
    api.seek(c.plan.length);
    if (api.lost !== sim.lost) problems.push(`end: page lost ${api.lost}, simulate ${sim.lost}`);
    if (api.unique !== sim.unique) problems.push(`end: page unique ${api.unique}, simulate ${sim.unique}`);
    if (String(elements.get("lost").textContent) !== String(sim.lost)) problems.push("lost counter shows " + elements.get("lost").textContent);
    if (problems.length) { failures++; console.log("FAIL " + what + ": " + problems.join("; ")); }
    else console.log("ok " + what + " (lost " + sim.lost + ")");
  }
console.log(runs + " pages, " + failures + " failing, " + flaggedTotal + " flagged frames");
if (flaggedTotal === 0) { console.log("FAIL: no frame rests on a sensitive cell: the cases test nothing there"); failures++; }
process.exit(failures ? 1 : 0);
