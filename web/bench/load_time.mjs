// The page's load times against a collection of 1,000 models (README "The web page"): copies of
// 20 TOSCA meshes (those of scripts/bench-http that exist) made by `reebdex bench-fill`, served by the real daemon, opened in Debian's
// chromium. Per run, a fresh browser context: the page until its collection picker and the first
// page of models (with their stored thumbnails) are there, then a search
// with michael3 (not in the collection) until the 10 results are listed and until their 10
// stored thumbnails are shown. Prints medians. usage: node bench/load_time.mjs [RUNS]
import { execFileSync } from "node:child_process";
import { existsSync } from "node:fs";

import { launchChromium } from "../tests/browser.mjs";
import { paths, startDaemon, toscaMesh } from "../tests/daemon.mjs";

const RUNS = Number(process.argv[2] ?? 7);
const MODELS = 1000;
const SOURCES = ["cat0", "cat1", "centaur0", "david0", "david1", "dog0", "dog1", "gorilla_01", "horse0",
  "horse5", "michael0", "michael1", "victoria0", "victoria1", "wolf0", "wolf1", "man_01", "woman_01", "cat2", "dog2"]
  .filter((name) => existsSync(toscaMesh(name)));  // the list of scripts/bench-http

const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

const daemon = await startDaemon({
  fill: (db) => execFileSync(paths.binary, ["bench-fill", "--db", db, "--collection", "bench", "--models",
    String(MODELS), ...SOURCES.map(toscaMesh)], { stdio: "ignore" }),
});
const browser = await launchChromium();
const rows = { page: [], loadEvent: [], results: [], thumbnails: [] };
try {
  for (let run = 0; run < RUNS; ++run) {
    const context = await browser.newContext({ viewport: { width: 1400, height: 1000 } });
    const page = await context.newPage();
    page.setDefaultTimeout(120000);
    const start = Date.now();
    await page.goto(daemon.url);
    await page.waitForSelector("body[data-ready=true]");
    rows.page.push(Date.now() - start);
    rows.loadEvent.push(await page.evaluate(() => performance.getEntriesByType("navigation")[0].loadEventEnd));
    await page.setInputFiles("#mesh-file", toscaMesh("michael3"));
    await page.waitForSelector("body[data-search=drawn]");
    const times = await page.evaluate(() => [Number(document.body.dataset.resultsMs), Number(document.body.dataset.drawnMs)]);
    rows.results.push(times[0]);
    rows.thumbnails.push(times[1]);
    await context.close();
  }
} finally {
  await browser.close();
  await daemon.stop();
}
console.log(`| what (${MODELS} models, median of ${RUNS} runs) | ms |`);
console.log("|---|---:|");
console.log(`| page opened until its load event | ${median(rows.loadEvent).toFixed(0)} |`);
console.log(`| page opened until the collection picker and the first page of models are there | ${median(rows.page).toFixed(0)} |`);
console.log(`| mesh chosen until the 10 ranked results are listed | ${median(rows.results).toFixed(0)} |`);
console.log(`| mesh chosen until their 10 stored thumbnails are shown | ${median(rows.thumbnails).toFixed(0)} |`);
console.log(JSON.stringify(rows));
