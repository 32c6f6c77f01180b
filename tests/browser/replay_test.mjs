// Browser test of `tiltlab replay`: headless Debian Chromium driven by playwright-core.
// For each case it writes a world, asks `tiltlab simulate --json` for the final unique
// count, writes the replay page, loads it, checks that the page's own simulator agrees
// with tiltlab's embedded trace, steps, pauses, plays to the end, compares the displayed
// final unique count with simulate's, and checks a screenshot is not blank.
//
//   node replay_test.mjs TILTLAB_BINARY [WORK_DIR]
// Exit status: 0 pass, 1 fail, 77 skip (no chromium) — see run_browser_test.sh.
import { execFileSync } from "node:child_process";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import { pathToFileURL } from "node:url";

const CHROMIUM = process.env.TILT_CHROMIUM || "/usr/bin/chromium";
const tiltlab = process.argv[2];
if (!tiltlab) { console.error("usage: node replay_test.mjs TILTLAB [WORK_DIR]"); process.exit(1); }
if (!fs.existsSync(CHROMIUM)) { console.log(`SKIP: ${CHROMIUM} not found`); process.exit(77); }
let chromium;
try {
  ({ chromium } = await import("playwright-core"));
} catch (e) {
  console.error("FAIL: playwright-core is not installed: run `npm ci` in tests/browser (" + e.message + ")");
  process.exit(1);
}
const work = process.argv[3] || fs.mkdtempSync(path.join(os.tmpdir(), "tilt-browser-"));
fs.mkdirSync(work, { recursive: true });

const cases = [
  {
    name: "small-discrete",
    world: ["#########", "#...#...#", "#.#...#.#", "#...#...#", "#########"].join("\n") + "\n",
    plan: "ullulldrrrdruulllluuullrrdd",
    args: [],
  },
  {
    name: "large-sticky",
    world: ["########", "#o.o...#", "#..##..#", "#o...o.#", "#.....T#", "########"].join("\n") + "\n",
    plan: "rrrrrdddrrrdrrdrlrdrr",
    args: ["--particles", "large"],
  },
  {
    name: "large-maximal-sticky",
    world: ["#########", "#o.o..o.#", "#.o##...#", "#o..o.o.#", "#..o...T#", "#########"].join("\n") + "\n",
    plan: "rdlurdrdlldrurd",
    args: ["--particles", "large", "--model", "maximal"],
  },
  {
    name: "large-discrete-no-sticky",
    world: ["########", "#oo.o..#", "#.o##.o#", "#o..o..#", "#......#", "########"].join("\n") + "\n",
    plan: "rrdlldrruulddr",
    args: ["--particles", "large", "--no-sticky"],
  },
  {
    name: "small-maximal",
    world: ["##########", "#........#", "#..##....#", "#......#.#", "#.#......#", "##########"].join("\n") + "\n",
    plan: "ldrulurdlurdldru",
    args: ["--model", "maximal"],
  },
  {
    name: "exits-sensitive",  // particles lost through the exits; some frames rest on X
    world: ["#########", "#o.o..o.E", "#.X##.o.#", "#o..o.X.#", "#E....o.#", "#########"].join("\n") + "\n",
    plan: "rrdlldrul",
    args: [],
  },
];

let failures = 0;
// Decodes a PNG screenshot inside the page and counts dark, particle-coloured and distinct pixels.
async function pixelStats(page, png) {
  return page.evaluate(async (b64) => {
    const img = new Image();
    img.src = "data:image/png;base64," + b64;
    await img.decode();
    const cv = document.createElement("canvas");
    cv.width = img.width; cv.height = img.height;
    const g = cv.getContext("2d");
    g.drawImage(img, 0, 0);
    const d = g.getImageData(0, 0, img.width, img.height).data;
    let dark = 0, particle = 0;
    const colours = new Set();
    for (let i = 0; i < d.length; i += 4) {
      const r = d[i], gg = d[i + 1], b = d[i + 2];
      if (r + gg + b < 300) dark++;
      if ((b > 120 && r < 80) || (r > 180 && gg > 100 && gg < 170 && b < 60)) particle++;  // blue / orange
      if (colours.size < 64) colours.add((r << 16) | (gg << 8) | b);
    }
    return { width: img.width, height: img.height, dark, particle, colours: colours.size };
  }, png.toString("base64"));
}
const fail = (c, msg) => { console.error(`FAIL [${c.name}]: ${msg}`); failures++; };

// A fresh profile each run (playwright passes it to chromium as --user-data-dir).
const profile = fs.mkdtempSync(path.join(os.tmpdir(), "tilt-chromium-profile-"));
const browser = await chromium.launchPersistentContext(profile, {
  executablePath: CHROMIUM,
  headless: true,
  viewport: { width: 1100, height: 800 },
  args: ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync"],
});
try {
  for (const c of cases) {
    const worldFile = path.join(work, c.name + ".tilt");
    const page_file = path.join(work, c.name + ".html");
    fs.writeFileSync(worldFile, c.world);
    const sim = JSON.parse(execFileSync(tiltlab, ["simulate", worldFile, "--moves", c.plan, "--json", ...c.args]).toString());
    execFileSync(tiltlab, ["replay", worldFile, "--plan", c.plan, "-o", page_file, ...c.args]);
    const page = await browser.newPage();
    const errors = [];
    page.on("pageerror", (e) => errors.push(e.message));
    page.on("request", (r) => { if (!r.url().startsWith("file:") && !r.url().startsWith("data:")) errors.push("network request " + r.url()); });
    await page.goto(pathToFileURL(page_file).href);
    await page.waitForSelector("body[data-check]", { timeout: 30000 });
    const check = await page.getAttribute("body", "data-check");
    if (check !== "ok") fail(c, "page simulator disagrees with tiltlab: " + (await page.textContent("#check")));
    if ((await page.textContent("#step-total")).trim() !== String(c.plan.length)) fail(c, "wrong step total");

    // Step once and look at the world canvas: particles must be drawn.
    await page.click("#step");
    const canvasStats = await pixelStats(page, await page.locator("#world").screenshot());
    if (canvasStats.particle < 20) fail(c, `no particles drawn on the canvas after one step (${canvasStats.particle} px)`);
    if (canvasStats.dark < 50) fail(c, "no obstacles drawn on the canvas");
    if ((await page.textContent("#step-now")).trim() !== "1") fail(c, "step button did not advance to 1");
    if ((await page.textContent("#command")).trim()[0] !== c.plan[0]) fail(c, "command shown is not the first move");
    await page.$eval("#speed", (el) => { el.value = "30"; el.dispatchEvent(new Event("input")); });
    await page.click("#play");
    await page.waitForFunction(() => window.tiltReplay.step >= 2, null, { timeout: 10000 });
    await page.click("#play");  // pause
    const paused = await page.evaluate(() => window.tiltReplay.step);
    await page.waitForTimeout(600);
    if ((await page.evaluate(() => window.tiltReplay.step)) !== paused) fail(c, "pause did not stop the animation");
    if ((await page.getAttribute("body", "data-state")) !== "paused") fail(c, "state is not paused");

    // Full speed to the end.
    await page.$eval("#speed", (el) => { el.value = "100"; el.dispatchEvent(new Event("input")); });
    await page.click("#play");
    await page.waitForSelector("body[data-state=finished]", { timeout: 60000 });
    const shownStep = (await page.textContent("#step-now")).trim();
    const shownUnique = Number((await page.textContent("#unique")).trim());
    if (shownStep !== String(c.plan.length)) fail(c, `ended at step ${shownStep}, not ${c.plan.length}`);
    if (shownUnique !== sim.unique) fail(c, `final unique shown ${shownUnique}, tiltlab simulate says ${sim.unique}`);
    if (sim.delivered !== undefined && c.args.includes("large")) {
      const d = Number((await page.textContent("#delivered")).trim());
      if (d !== sim.delivered) fail(c, `delivered shown ${d}, simulate says ${sim.delivered}`);
    }
    if ((await page.getAttribute("body", "data-check")) !== "ok") fail(c, "mismatch after playing: " + (await page.textContent("#check")));
    if (c.world.includes("E")) {
      const lost = Number((await page.textContent("#lost")).trim());
      if (lost !== sim.lost) fail(c, `lost shown ${lost}, simulate says ${sim.lost}`);
    }

    // Screenshot: decode it in the page and count the colours that are not background.
    const shot = await page.screenshot({ fullPage: true });
    fs.writeFileSync(path.join(work, c.name + ".png"), shot);
    const stats = await pixelStats(page, shot);
    if (stats.width < 100 || stats.height < 100) fail(c, "screenshot too small");
    if (stats.dark < 500) fail(c, `screenshot looks blank (${stats.dark} dark pixels)`);
    if (stats.colours < 4) fail(c, "screenshot has almost no colours");
    if (errors.length) fail(c, "page errors: " + errors.join("; "));
    console.log(`ok [${c.name}] ${c.plan.length} steps, final unique ${shownUnique} (simulate ${sim.unique}), ` +
                `screenshot ${stats.width}x${stats.height} with ${stats.dark} dark pixels`);
    await page.close();
  }

  // Differential: seeded random worlds and plans under every model; the page's simulator
  // must agree with tiltlab's trace at every step (verification only, no playing).
  {
    let seed = 12345;
    const rand = () => { seed = (Math.imul(seed, 1103515245) + 12345) >>> 0; return seed / 4294967296; };
    const models = [[], ["--model", "maximal"], ["--particles", "large"], ["--particles", "large", "--model", "maximal"],
                    ["--particles", "large", "--no-sticky"], ["--particles", "large", "--model", "maximal", "--no-sticky"]];
    let checked = 0;
    for (let k = 0; k < 18; k++) {
      const w = 4 + Math.floor(rand() * 7), h = 3 + Math.floor(rand() * 6);
      const rows = [];
      for (let y = 0; y < h; y++) {
        let row = "";
        for (let x = 0; x < w; x++) {
          const r = rand();
          row += r < 0.25 ? "#" : r < 0.55 ? "o" : r < 0.62 ? "T" : ".";
        }
        rows.push(row);
      }
      if (!rows.join("").includes("o")) rows[0] = "o" + rows[0].slice(1);
      let plan = "";
      for (let i = 0; i < 25; i++) plan += "udlr"[Math.floor(rand() * 4)];
      const c = { name: `random-${k}` };
      const worldFile = path.join(work, c.name + ".tilt"), pageFile = path.join(work, c.name + ".html");
      fs.writeFileSync(worldFile, rows.join("\n") + "\n");
      const args = models[k % models.length];
      execFileSync(tiltlab, ["replay", worldFile, "--plan", plan, "-o", pageFile, ...args]);
      const page = await browser.newPage();
      await page.goto(pathToFileURL(pageFile).href);
      await page.waitForSelector("body[data-check]", { timeout: 30000 });
      if ((await page.getAttribute("body", "data-check")) !== "ok")
        fail(c, `${args.join(" ")}: ${await page.textContent("#check")} (world ${worldFile}, plan ${plan})`);
      else checked++;
      await page.close();
    }
    console.log(`ok [random] ${checked}/18 random worlds: the page's simulator matches tiltlab at every step`);
  }

  // A large world draws cells of 3 px: the one particle left at the end must still show as
  // a mark of several pixels (issue 17: particles vanished after step 0 on the leaf).
  {
    const c = { name: "large-world-end" };
    const W = 300, H = 200, rows = [];
    for (let y = 0; y < H; y++) rows.push(y === 0 || y === H - 1 ? "#".repeat(W) : "#" + ".".repeat(W - 2) + "#");
    const worldFile = path.join(work, c.name + ".tilt"), pageFile = path.join(work, c.name + ".html");
    fs.writeFileSync(worldFile, rows.join("\n") + "\n");
    execFileSync(tiltlab, ["replay", worldFile, "--plan", "ul", "--model", "maximal", "-o", pageFile]);
    const page = await browser.newPage();
    await page.goto(pathToFileURL(pageFile).href);
    await page.waitForSelector("body[data-check]", { timeout: 30000 });
    await page.$eval("#scrub", (el) => { el.value = el.max; el.dispatchEvent(new Event("input")); });
    if ((await page.textContent("#unique")).trim() !== "1") fail(c, "the plan does not end with one particle");
    const stats = await pixelStats(page, await page.locator("#world").screenshot());
    if (stats.particle < 25) fail(c, `the last particle covers ${stats.particle} px (cells of 3 px; want a mark of >= 25 px)`);
    else console.log(`ok [${c.name}] the last particle covers ${stats.particle} px`);
    await page.close();
  }

  // The check is not vacuous: a page whose embedded trace was altered at step 1 must say so.
  {
    const c = { name: "tampered-trace" };
    const html = fs.readFileSync(path.join(work, cases[0].name + ".html"), "utf8");
    const bad = html.replace(/"unique":\[(\d+),(\d+)/, (m, a, b) => `"unique":[${a},${Number(b) + 1}`);
    if (bad === html) fail(c, "could not alter the trace");
    const badFile = path.join(work, "tampered.html");
    fs.writeFileSync(badFile, bad);
    const page = await browser.newPage();
    await page.goto(pathToFileURL(badFile).href);
    await page.waitForSelector("body[data-check]", { timeout: 30000 });
    const verdict = await page.getAttribute("body", "data-check");
    const text = await page.textContent("#check");
    if (verdict !== "mismatch" || !text.includes("step 1")) fail(c, `altered trace not detected: ${verdict} / ${text}`);
    else console.log(`ok [${c.name}] the page reports: ${text}`);
    await page.close();
  }
} finally {
  await browser.close();
  fs.rmSync(profile, { recursive: true, force: true });
}
if (failures) { console.error(`${failures} failure(s); pages and screenshots in ${work}`); process.exit(1); }
console.log("browser test passed");
