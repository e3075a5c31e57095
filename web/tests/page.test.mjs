// The web page in Debian's chromium against the real daemon (with keys) over real TOSCA meshes:
// the key field, a search by uploading cat3 (held out), the results, the match view, a model's
// chart view and λ plot. Screenshots go to build/web-test-artefacts/.
import assert from "node:assert/strict";
import { mkdirSync, readFileSync } from "node:fs";
import { join } from "node:path";
import { after, before, test } from "node:test";

import { canvasInk, launchChromium } from "./browser.mjs";
import { paths, startDaemon, toscaMesh } from "./daemon.mjs";

const SEARCH_KEY = "web-test-search-key";
const INDEXED = ["cat0", "cat1", "cat4", "horse0", "horse5", "centaur0", "dog0", "david0", "david1"];

let daemon, browser, page, searchAnswer;

before(async () => {
  mkdirSync(paths.artefacts, { recursive: true });
  daemon = await startDaemon({ meshes: INDEXED, env: { REEBDEX_SEARCH_KEY: SEARCH_KEY, REEBDEX_ADMIN_KEY: "web-test-admin-key" } });
  browser = await launchChromium();
  page = await browser.newPage({ viewport: { width: 1400, height: 1100 } });
  page.setDefaultTimeout(60000);
  await page.goto(daemon.url);
});

after(async () => {
  await browser?.close();
  await daemon?.stop();
});

const apiGet = async (path) => {
  const r = await fetch(daemon.url + path, { headers: { Authorization: `Bearer ${SEARCH_KEY}` } });
  assert.equal(r.status, 200, path);
  return r.json();
};

const apiSearch = async (name) => {
  const r = await fetch(`${daemon.url}/v1/collections/tosca/search?k=10&filename=${name}.off`, {
    method: "POST",
    body: readFileSync(toscaMesh(name)),
    headers: { Authorization: `Bearer ${SEARCH_KEY}` },
  });
  assert.equal(r.status, 200);
  return r.json();
};

test("without the key the page says unauthorized; with it the collections load, and the key is stored nowhere", async () => {
  await page.waitForSelector("#status.error");
  assert.match(await page.textContent("#status"), /unauthorized/);
  await page.fill("#api-key", SEARCH_KEY);
  await page.press("#api-key", "Enter");
  await page.waitForFunction(() => document.querySelector("#collection").options.length > 0);
  assert.equal(await page.inputValue("#collection"), "tosca");
  const stored = await page.evaluate(() => [localStorage.length, sessionStorage.length, document.cookie]);
  assert.deepEqual(stored, [0, 0, ""]);
});

test("uploading a mesh shows ranked results: distances ascending, the query's class first, thumbnails drawn", async () => {
  await page.setInputFiles("#mesh-file", toscaMesh("cat3"));
  await page.waitForSelector("body[data-search=drawn]");
  // The same search straight from the API (analysis and ranking are deterministic).
  searchAnswer = await apiSearch("cat3");
  const rows = await page.$$eval(".result", (items) => items.map((li) => ({
    id: li.dataset.id,
    label: li.querySelector(".label").textContent,
    distance: Number(li.querySelector(".distance").dataset.value),
    parts: li.querySelector(".parts").textContent,
  })));
  assert.equal(rows.length, INDEXED.length);
  // Each result shows why it ranked there: the two parts of its distance, as the API gives them.
  for (let i = 0; i < rows.length; ++i) {
    const r = searchAnswer.results[i];
    assert.equal(rows[i].parts, `rcu ${r.rcu.toFixed(4)} · spectral ${r.spectral.toFixed(4)}`);
  }
  assert.deepEqual(rows.map((r) => r.id), searchAnswer.results.map((r) => r.id));
  for (let i = 1; i < rows.length; ++i) assert.ok(rows[i - 1].distance <= rows[i].distance, "ascending distances");
  assert.equal(rows[0].label, "(cat)");
  for (let i = 0; i < rows.length; ++i) {
    const ink = await canvasInk(page, `.result:nth-child(${i + 1}) canvas`);
    assert.ok(ink.ink > 0.05, `thumbnail ${i} is drawn (${ink.ink})`);
  }
  await page.screenshot({ path: join(paths.artefacts, "results.png"), fullPage: true });
});

test("the match view draws query and result in 3D, matched charts coloured, and lists the matched pairs", async () => {
  await page.click(".result:nth-child(1) .compare");
  await page.waitForSelector("#match-view[data-state=ready]");
  for (const canvas of ["#match-query", "#match-result"]) {
    const ink = await canvasInk(page, canvas);
    assert.ok(ink.ink > 0.05, `${canvas} is not blank (${ink.ink})`);
    assert.ok(ink.coloured > 0.02, `${canvas} shows coloured charts (${ink.coloured})`);
  }
  const pairs = await page.$$eval("#match-legend .pair", (items) =>
    items.map((li) => [Number(li.dataset.queryChart), Number(li.dataset.modelChart)]));
  const top = searchAnswer.results[0];
  assert.ok(pairs.length > 0);
  assert.deepEqual(pairs, top.matches.map((m) => [m.query_chart, m.model_chart]));
  await page.locator("#match-view").screenshot({ path: join(paths.artefacts, "match-view.png") });
});

test("a model's chart view has the API's chart, disk and annulus counts, its Reeb graph, and λ plots", async () => {
  const id = "horse0.off";  // `reebdex index` names models by file name
  await page.selectOption("#model-picker", id);
  await page.waitForFunction((want) => document.querySelector("#model-view").dataset.state === "ready" &&
    document.querySelector("#model-title").textContent.startsWith(want), id);
  const stored = await apiGet(`/v1/collections/tosca/models/${id}`);
  const disks = stored.charts.filter((c) => c.type === "disk").length;
  const counts = await page.$eval("#chart-counts", (p) => ({ ...p.dataset }));
  assert.deepEqual(counts, { charts: String(stored.charts.length), disks: String(disks), annuli: String(stored.charts.length - disks) });
  assert.equal(await page.locator("#chart-table tbody tr").count(), stored.charts.length);
  assert.equal(await page.locator("#chart-table tr.disk").count(), disks);
  const analysed = await apiGet(`/v1/collections/tosca/models/${id}/charts`);
  assert.equal(await page.locator("#reeb-graph line.arc").count(), analysed.reeb_graph.arcs.length);
  assert.equal(await page.locator("#reeb-graph circle.node").count(), analysed.reeb_graph.nodes.length);
  const ink = await canvasInk(page, "#model-canvas");
  assert.ok(ink.ink > 0.05 && ink.coloured > 0.02, `the chart view is drawn (${ink.ink}, ${ink.coloured})`);
  assert.equal(await page.locator("#signature-plot polyline.signature").count(), 3);
  await page.check("#chart-table tbody tr:nth-child(4) input");
  assert.equal(await page.locator("#signature-plot polyline.signature").count(), 4);
  const points = await page.getAttribute("#signature-plot polyline.signature", "points");
  assert.equal(points.split(" ").length, 64);
  await page.locator("#model-view").screenshot({ path: join(paths.artefacts, "model-view.png") });
  await page.screenshot({ path: join(paths.artefacts, "page.png"), fullPage: true });
});
