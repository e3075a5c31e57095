// The web page in Debian's chromium against the real daemon (with keys) over real TOSCA meshes,
// in the order a person would go: the key; the start page; the collection page by page; a
// search by uploading cat3 (held out), its progress, the query and the results; the match view;
// a model's chart view; a search for a part of a shape (a part cut out of cat3) and its partial
// match; a failed search; another collection; then, with the admin key, a collection made with
// settings, meshes imported into it, a model and the collection deleted.
// Screenshots of each state go to build/web-test-artefacts/ (REEBDEX_WEB_ARTEFACTS).
import assert from "node:assert/strict";
import { mkdirSync, mkdtempSync, readFileSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { basename, join } from "node:path";
import { after, before, test } from "node:test";

import { boxInViewport, canvasColours, canvasInk, launchChromium, phasesInOrder, progressSeen, throttleUploads, watchProgress } from "./browser.mjs";
import { cutPart, indexMeshes, paths, startDaemon, toscaMesh } from "./daemon.mjs";

const SEARCH_KEY = "web-test-search-key", ADMIN_KEY = "web-test-admin-key";
// 15 models: more than the browser's page of 12. cat3, the query, is not among them.
const INDEXED = ["cat0", "cat1", "cat4", "horse0", "horse5", "centaur0", "dog0", "david0", "david1",
  "wolf0", "gorilla_01", "michael0", "victoria0", "man_01", "woman_01"];
const OTHER = ["cat10", "wolf1", "dog1"];  // a second collection, to switch to
const PAGE_SIZE = 12;

let daemon, browser, page, searchAnswer;
// The part searched for in partial mode: one cut out of cat3 (held out) by `reebdex cut-parts`,
// beside parts of dog0 and horse0, as the partial benchmark cuts them.
let partDir, partFile, partialAnswer;
const searchUrls = [];  // every search request the page made, in order

before(async () => {
  mkdirSync(paths.artefacts, { recursive: true });
  daemon = await startDaemon({
    fill: (db) => {
      indexMeshes(db, "tosca", INDEXED);
      indexMeshes(db, "other", OTHER);
    },
    env: { REEBDEX_SEARCH_KEY: SEARCH_KEY, REEBDEX_ADMIN_KEY: ADMIN_KEY },
  });
  partDir = mkdtempSync(join(tmpdir(), "reebdex-web-parts-"));
  partFile = cutPart(partDir, ["cat3", "dog0", "horse0"], "cat3");
  browser = await launchChromium();
  page = await browser.newPage({ viewport: { width: 1400, height: 1100 } });
  page.setDefaultTimeout(60000);
  page.on("request", (request) => {
    if (/\/v1\/collections\/[^/]+\/search\?/.test(request.url())) searchUrls.push(request.url());
  });
  await page.goto(daemon.url);
});

after(async () => {
  await browser?.close();
  await daemon?.stop();
  if (partDir) rmSync(partDir, { recursive: true, force: true });
});

// A whole-page picture starts from the top, so that the sticky header sits there.
const shot = async (name, { fullPage = false } = {}) => {
  if (fullPage) await page.evaluate(() => scrollTo(0, 0));
  await page.screenshot({ path: join(paths.artefacts, name), fullPage });
};
const shotOf = (selector, name) => page.locator(selector).screenshot({ path: join(paths.artefacts, name) });

const apiCall = (path, init = {}) =>
  fetch(daemon.url + path, { ...init, headers: { Authorization: `Bearer ${ADMIN_KEY}`, ...(init.headers ?? {}) } });

const apiGet = async (path) => {
  const r = await apiCall(path);
  assert.equal(r.status, 200, path);
  return r.json();
};

const apiSearch = async (collection, name, body = readFileSync(toscaMesh(name))) =>
  apiCall(`/v1/collections/${collection}/search?k=10&filename=${name}.off`, { method: "POST", body });

const ids = (selector) => page.$$eval(selector, (items) => items.map((li) => li.dataset.id));

// Each thumbnail of the list has settled, and every one is a picture the browser decoded.
async function assertThumbnailsLoaded(listSelector) {
  const images = await page.$$eval(`${listSelector} img.thumbnail`, (imgs) =>
    imgs.map((img) => ({ state: img.dataset.state, width: img.naturalWidth, src: img.src, title: img.title })));
  assert.ok(images.length > 0, `${listSelector} has thumbnails`);
  for (const image of images) {
    assert.equal(image.state, "loaded", `thumbnail loaded (${image.title})`);
    assert.ok(image.width > 0, "its picture was decoded (naturalWidth > 0)");
    assert.match(image.src, /^blob:/, "shown through a blob URL, since an <img> cannot send the key");
  }
}

// The collection panel shows `name` with its page of models and their thumbnails settled.
function waitForCollection(name) {
  return page.waitForFunction((want) => document.querySelector("#collection-panel").dataset.collection === want &&
    document.querySelector("#model-browser .models").dataset.state === "drawn", name);
}

async function search(name) {
  await page.setInputFiles("#mesh-file", toscaMesh(name));
  await page.waitForSelector("body[data-search=drawn]");
}

test("without the key the page says unauthorized; with it the collections load, and the key is stored nowhere", async () => {
  await page.waitForSelector("#status.error");
  assert.match(await page.textContent("#status"), /unauthorized/);
  await page.fill("#api-key", SEARCH_KEY);
  await page.press("#api-key", "Enter");
  await page.waitForFunction(() => document.querySelector("#collection").options.length > 0);
  await page.selectOption("#collection", "tosca");
  await waitForCollection("tosca");
  const stored = await page.evaluate(() => [localStorage.length, sessionStorage.length, document.cookie]);
  assert.deepEqual(stored, [0, 0, ""]);
});

test("the start page shows search and the collection, and no empty Reeb charts or match panel", async () => {
  for (const empty of ["#model-view", "#match-view", "#query-view"])
    assert.equal(await page.isVisible(empty), false, `${empty} is not shown before it has something`);
  assert.equal(await page.isVisible("text=Reeb charts of"), false);
  assert.ok(await page.isVisible("#search-panel #drop-zone"));
  assert.equal(await page.textContent("#collection-name"), "tosca");
  assert.match(await page.textContent("#collection-summary"), new RegExp(`^${INDEXED.length} models`));
  await shot("start-page.png");
});

test("the collection is browsed page by page in the API's order, each model with its stored thumbnail", async () => {
  const first = await apiGet(`/v1/collections/tosca/models?offset=0&limit=${PAGE_SIZE}`);
  assert.equal(first.total, INDEXED.length);
  assert.deepEqual(await ids("#model-browser li.model"), first.results.map((m) => m.id));
  await assertThumbnailsLoaded("#model-browser");
  assert.equal(await page.isDisabled("#model-browser .previous"), true);
  await page.click("#model-browser .next");
  await page.waitForSelector(`#model-browser .models[data-offset="${PAGE_SIZE}"][data-state=drawn]`);
  const second = await apiGet(`/v1/collections/tosca/models?offset=${PAGE_SIZE}&limit=${PAGE_SIZE}`);
  assert.equal(second.results.length, INDEXED.length - PAGE_SIZE);
  assert.deepEqual(await ids("#model-browser li.model"), second.results.map((m) => m.id));
  await assertThumbnailsLoaded("#model-browser");
  assert.equal(await page.textContent("#model-browser .page-text"), `13–${INDEXED.length} of ${INDEXED.length}`);
  assert.equal(await page.isDisabled("#model-browser .next"), true);
  await shotOf("#collection-panel", "browser-page-2.png");
  await page.click("#model-browser .previous");
  await page.waitForSelector("#model-browser .models[data-offset='0'][data-state=drawn]");
  assert.deepEqual(await ids("#model-browser li.model"), first.results.map((m) => m.id));
});

test("a large upload shows its progress: the bar fills while the mesh goes up, then 'analysing… N s', then the results", async () => {
  await watchProgress(page, "#search-progress");
  await throttleUploads(page, 150 * 1024);  // cat3.off, 440 kB: about 3 s
  try {
    await page.setInputFiles("#mesh-file", toscaMesh("cat3"));
    await page.waitForSelector("#search-progress[data-phase=uploading]");
    await shotOf("#search-panel", "search-uploading.png");
    await page.waitForSelector("body[data-search=drawn]");
  } finally {
    await throttleUploads(page, null);
  }
  const states = await progressSeen(page, "#search-progress");
  // "receiving" (the answer's bytes coming down) may flash by between analysing and done.
  assert.deepEqual(phasesInOrder(states).filter((p) => p !== "receiving"), ["uploading", "analysing", "done"]);
  const uploading = states.filter((s) => s.phase === "uploading").map((s) => s.value);
  assert.ok(new Set(uploading).size >= 3, `the bar moved while uploading (${uploading.join(", ")})`);
  for (let i = 1; i < uploading.length; ++i) assert.ok(uploading[i] >= uploading[i - 1], "and never went back");
  assert.equal(uploading.at(-1), 1, "it reached 100 %");
  assert.ok(states.some((s) => s.phase === "uploading" && /cat3\.off .*: 100 %/.test(s.text)));
  const analysing = states.filter((s) => s.phase === "analysing");
  assert.ok(analysing.every((s) => /^analysing cat3\.off on the daemon… \d+ s$/.test(s.text) && s.value === null));
  assert.match(await page.textContent("#search-progress .progress-text"), /^10 results in \d+ ms/);
});

test("uploading a mesh shows ranked results: the API's order, distances ascending, the query's class first, stored thumbnails", async () => {
  await search("cat3");
  // The same search straight from the API (analysis and ranking are deterministic).
  searchAnswer = await (await apiSearch("tosca", "cat3")).json();
  const rows = await page.$$eval(".result", (items) => items.map((li) => ({
    id: li.dataset.id,
    label: li.querySelector(".label").textContent,
    distance: Number(li.querySelector(".distance").dataset.value),
    parts: li.querySelector(".parts").textContent,
  })));
  assert.equal(rows.length, 10);
  // Each result shows why it ranked there: the three parts of its distance, as the API gives them,
  // and the list the weights it was ranked with (ranking auto: the agreement that chose them).
  for (let i = 0; i < rows.length; ++i) {
    const r = searchAnswer.results[i];
    assert.equal(typeof r.rigid, "number", "every model has its rigid term");
    assert.equal(rows[i].parts,
      `rcu ${r.rcu.toFixed(4)} · spectral ${r.spectral.toFixed(4)} · rigid ${r.rigid.toFixed(4)}`);
  }
  // (The page's collection has fewer models than the agreement measures: counted as even.)
  const w = searchAnswer.weights;
  assert.ok(w.agreement.models < w.agreement.minimum);
  assert.equal(w.rigid_weight, 0.45);
  assert.equal(await page.textContent("#results-weights"),
    `ranked with rigid weight 0.45, spectral weight ${w.spectral_weight.toFixed(2)} ` +
    `(auto: ${w.agreement.models} models, too few to measure: even)`);
  assert.deepEqual(rows.map((r) => r.id), searchAnswer.results.map((r) => r.id));
  for (let i = 1; i < rows.length; ++i) assert.ok(rows[i - 1].distance <= rows[i].distance, "ascending distances");
  assert.equal(rows[0].label, "(cat)");
  await assertThumbnailsLoaded("#results");
  await shot("results.png", { fullPage: true });
});

test("the query itself is shown: its analysed mesh in chart colours, with the API's counts", async () => {
  assert.ok(await page.isVisible("#query-view"));
  const ink = await canvasInk(page, "#query-canvas");
  assert.ok(ink.ink > 0.05 && ink.coloured > 0.02, `the query is drawn in colour (${ink.ink}, ${ink.coloured})`);
  const shown = await page.$eval("#query-view", (f) => ({ ...f.dataset }));
  const q = searchAnswer.query;
  assert.deepEqual(shown, { vertices: String(q.vertices), charts: String(q.charts) });
  assert.equal(await page.textContent("#query-caption"),
    `cat3.off: ${q.vertices} vertices, ${q.faces} faces, genus ${q.genus}; ${q.charts} charts (${q.disks} disks, ${q.annuli} annuli)` +
    (q.repairs.length ? `; repaired: ${q.repairs.map((r) => r.kind).join(", ")}` : ""));
  await shotOf("#search-panel", "query-view.png");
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
  // Beside the charts, each part of the distance, the rigid one included, and the weights.
  const terms = await page.$$eval("#match-terms .term", (items) =>
    items.map((li) => [li.dataset.term, Number(li.dataset.value), li.textContent]));
  assert.deepEqual(terms, ["rcu", "spectral", "rigid"].map((t) => [t, top[t], `${t} ${top[t].toFixed(4)}`]));
  assert.match(await page.textContent("#match-terms .weights"),
    new RegExp(`^rigid weight ${searchAnswer.weights.rigid_weight.toFixed(2)}, spectral weight 0\\.95 \\(auto: `));
  await shotOf("#match-view", "match-view.png");
});

test("'charts' after 'compare' scrolls the chart view into sight, its heading just below the header", async () => {
  const id = searchAnswer.results[1].id;
  await page.click(".result:nth-child(2) .charts");
  await page.waitForSelector("#model-view[data-state=ready]");
  const pageTop = await page.$eval("#model-view", (s) => s.getBoundingClientRect().top + scrollY);
  assert.ok(pageTop > page.viewportSize().height * 0.4, `unscrolled, the view would start low on the screen (${pageTop} px)`);
  await page.waitForFunction(() => {  // smooth scrolling takes a moment
    const top = document.querySelector("#model-view").getBoundingClientRect().top;
    return top >= document.querySelector("header").getBoundingClientRect().bottom - 1 && top < innerHeight * 0.2;
  });
  const box = await boxInViewport(page, "#model-view");
  assert.ok(box.top < box.viewport * 0.2, `the chart view's top is at ${box.top} of ${box.viewport}`);
  assert.ok((await page.textContent("#model-title")).startsWith(id));
  await shot("charts-after-compare.png");
});

test("a model's chart view (from the collection's list) has the API's chart, disk and annulus counts, its Reeb graph, and λ plots", async () => {
  const id = "horse0.off";  // `reebdex index` names models by file name
  await page.click(`#model-browser li.model[data-id="${id}"] .charts`);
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
  await shotOf("#model-view", "model-view.png");
  await shot("page.png", { fullPage: true });
});

// What the page says about a canvas's charts (match_view.js): ids drawn in colour and in grey.
const chartIds = (text) => (text ? text.split(" ").map(Number) : []);
const sortedSet = (values) => [...new Set(values)].sort((a, b) => a - b);
const modeOf = (url) => new URL(url).searchParams.get("mode");

test("'part of a shape' sends mode=partial ('whole shape', the default, sends none) and the results say they contain the part; the choice stays across searches and collections", async () => {
  assert.equal(await page.isChecked("#mode-global"), true, "whole shape is the default");
  assert.ok(searchUrls.length >= 2, "the searches before were seen");
  assert.deepEqual(searchUrls.map(modeOf), searchUrls.map(() => null), "a whole-shape search sends no mode");
  assert.equal(await page.textContent("#results-heading"), "most similar models");
  await page.check("#mode-partial");
  const before = searchUrls.length;
  await page.locator("#drop-zone").scrollIntoViewIfNeeded();
  await page.setInputFiles("#mesh-file", partFile);
  await page.waitForSelector("body[data-search=drawn]");
  assert.equal(searchUrls.length, before + 1);
  assert.equal(modeOf(searchUrls.at(-1)), "partial", searchUrls.at(-1));
  assert.equal(await page.textContent("#results-heading"), "models containing the part");
  assert.equal(await page.getAttribute("#results", "data-mode"), "partial");
  // Another collection and back: the choice is still "part of a shape", and is sent again.
  await page.selectOption("#collection", "other");
  await waitForCollection("other");
  assert.equal(await page.isChecked("#mode-partial"), true, "a collection switch keeps the choice");
  await page.selectOption("#collection", "tosca");
  await waitForCollection("tosca");
  assert.equal(await page.isChecked("#mode-partial"), true);
  await page.setInputFiles("#mesh-file", partFile);
  await page.waitForSelector("body[data-search=drawn]");
  assert.equal(modeOf(searchUrls.at(-1)), "partial", "the next search is partial too");
  assert.equal(await page.textContent("#results-heading"), "models containing the part");
  // The same search from the API, with the page's key: the page lists its ranking.
  const asked = await fetch(`${daemon.url}/v1/collections/tosca/search?k=10&mode=partial&geometry=1&filename=${basename(partFile)}`,
    { method: "POST", body: readFileSync(partFile), headers: { Authorization: `Bearer ${SEARCH_KEY}` } });
  assert.equal(asked.status, 200);
  partialAnswer = await asked.json();
  assert.equal(partialAnswer.mode, "partial");
  assert.ok(partialAnswer.results.length > 0);
  assert.deepEqual(await ids(".result"), partialAnswer.results.map((r) => r.id));
  await shotOf("#search-panel", "partial-results.png");
});

test("the partial match view shows where the part sits: the model's matched charts (the API's model_chart values) in one colour, the rest grey", async (t) => {
  const top = partialAnswer.results[0];
  await page.click(".result:nth-child(1) .compare");
  await page.waitForSelector("#match-view[data-state=ready]");
  assert.equal(await page.getAttribute("#match-view", "data-mode"), "partial");
  assert.ok((await page.textContent("#match-title")).startsWith(top.id));
  const region = sortedSet(top.matches.map((m) => m.model_chart));
  assert.ok(region.length > 0, "the part matched some charts");
  const analysed = await apiGet(`/v1/collections/tosca/models/${encodeURIComponent(top.id)}/charts`);
  const all = analysed.geometry.chart_types.map((_, c) => c);
  assert.ok(all.length > region.length, `the model has charts outside the region (${region.length} of ${all.length})`);
  const model = await page.$eval("#match-result", (c) => ({ ...c.dataset }));
  assert.deepEqual(chartIds(model.matchedCharts), region, "coloured: exactly the matched region");
  assert.deepEqual(chartIds(model.greyCharts), all.filter((c) => !region.includes(c)), "grey: all the rest");
  const colours = model.colours.split(" ");
  assert.equal(colours.length, 1, `the region has one colour (${model.colours})`);
  const query = await page.$eval("#match-query", (c) => ({ ...c.dataset }));
  assert.deepEqual(chartIds(query.matchedCharts), sortedSet(top.matches.map((m) => m.query_chart)));
  assert.equal(query.colours, model.colours, "the part's matched charts in the region's colour");
  // On screen: the model is drawn, part of it in the region's hue and the rest grey.
  assert.ok(analysed.geometry.face_charts.some((c) => region.includes(c)), "the region has triangles to draw");
  const drawn = await canvasColours(page, "#match-result", colours[0]);
  t.diagnostic(`${top.id}: region ${region.join(" ")} of ${all.length} charts; the canvas ${JSON.stringify(drawn)}`);
  assert.ok(drawn.ink > 0.05, `the model is drawn (${drawn.ink})`);
  assert.ok(drawn.coloured > 0.01, `some of it is coloured (${drawn.coloured})`);
  assert.ok(drawn.grey > 0.2, `the rest is grey (${drawn.grey})`);
  assert.ok(drawn.nearHue > 0.9, `the coloured pixels are the region's one colour (${drawn.nearHue})`);
  assert.match(await page.textContent("#match-legend .region"), /^matched region: model charts /);
  const pairs = await page.$$eval("#match-legend .pair", (items) =>
    items.map((li) => [Number(li.dataset.queryChart), Number(li.dataset.modelChart)]));
  assert.deepEqual(pairs, top.matches.map((m) => [m.query_chart, m.model_chart]));
  await shotOf("#match-view", "partial-match.png");
});

test("back to 'whole shape' a search is global again: no mode sent, 'most similar models', and matched pairs in their own colours", async () => {
  await page.check("#mode-global");
  await page.locator("#drop-zone").scrollIntoViewIfNeeded();
  await search("cat3");
  assert.equal(modeOf(searchUrls.at(-1)), null);
  assert.equal(await page.textContent("#results-heading"), "most similar models");
  assert.deepEqual(await ids(".result"), searchAnswer.results.map((r) => r.id));
  await page.click(".result:nth-child(1) .compare");
  await page.waitForSelector("#match-view[data-state=ready]");
  assert.equal(await page.getAttribute("#match-view", "data-mode"), "global");
  assert.equal(await page.locator("#match-legend .region").count(), 0);
  const top = searchAnswer.results[0];
  const colours = (await page.getAttribute("#match-result", "data-colours")).split(" ");
  assert.equal(colours.length, new Set(top.matches.map((m) => m.model_chart)).size, "one colour a matched pair");
  assert.deepEqual(chartIds(await page.getAttribute("#match-result", "data-matched-charts")),
    sortedSet(top.matches.map((m) => m.model_chart)));
});

test("a failed search shows its error in the search panel, in sight, and the old results, query and match go", async () => {
  const truncated = readFileSync(toscaMesh("cat3")).subarray(0, 4000);  // cut off mid-vertex list
  const refused = await apiSearch("tosca", "cat3", truncated);
  const { error } = await refused.json();
  assert.ok(refused.status >= 400);
  await page.locator("#drop-zone").scrollIntoViewIfNeeded();
  await page.setInputFiles("#mesh-file", { name: "cat3.off", mimeType: "application/octet-stream", buffer: truncated });
  await page.waitForSelector("body[data-search=failed]");
  assert.equal(await page.getAttribute("#search-error", "data-code"), error.code);
  assert.match(await page.textContent("#search-error"), new RegExp(error.code));
  const box = await boxInViewport(page, "#search-error");
  assert.ok(box && box.top >= box.header && box.bottom <= box.viewport, "the error is on screen");
  assert.equal(await page.locator("#results li").count(), 0, "no results of the previous search");
  assert.equal(await page.isVisible("#query-view"), false);
  assert.equal(await page.isVisible("#match-view"), false, "the match of the previous query went with it");
  assert.equal(await page.getAttribute("#status", "class"), "", "the header has no error: the panel has it");
  await shot("search-error.png");
});

test("switching collection clears the views of the previous one, drops a search in flight, and shows the new one's models", async () => {
  await search("cat3");
  await page.click(".result:nth-child(1) .compare");
  await page.waitForSelector("#match-view[data-state=ready]");
  await page.click(".result:nth-child(1) .charts");
  await page.waitForSelector("#model-view[data-state=ready]");
  // A search still uploading when the collection changes must not show up afterwards.
  await throttleUploads(page, 100 * 1024);
  await page.setInputFiles("#mesh-file", toscaMesh("cat3"));
  await page.waitForSelector("#search-progress[data-phase=uploading]");
  await page.selectOption("#collection", "other");
  await throttleUploads(page, null);
  await waitForCollection("other");
  await page.waitForTimeout(1500);  // time for the dropped search's answer, had it not been dropped
  for (const old of ["#match-view", "#model-view", "#query-view", "#search-progress", "#search-error"])
    assert.equal(await page.isVisible(old), false, `${old} of tosca is gone`);
  assert.equal(await page.locator("#results li").count(), 0);
  const models = await apiGet("/v1/collections/other/models");
  assert.deepEqual(await ids("#model-browser li.model"), models.results.map((m) => m.id));
  await shot("switched-collection.png", { fullPage: true });
  // A search now ranks the new collection, and the match view shows its models.
  await search("cat3");
  const answer = await (await apiSearch("other", "cat3")).json();
  assert.deepEqual(await ids(".result"), answer.results.map((r) => r.id));
  await page.click(".result:nth-child(1) .compare");
  await page.waitForSelector("#match-view[data-state=ready]");
  assert.ok((await page.textContent("#match-title")).startsWith(answer.results[0].id));
  await shot("switched-collection-searched.png", { fullPage: true });
});

test("with the search key, creating or deleting a collection is refused next to the button, and nothing changes", async () => {
  await page.fill("#new-collection-form [name=new-name]", "refused");
  await page.click("#create-collection");
  await page.waitForSelector("#create-error:not([hidden])");
  assert.equal(await page.getAttribute("#create-error", "data-code"), "forbidden");
  assert.match(await page.textContent("#create-error"), /admin key/);
  assert.equal((await apiCall("/v1/collections/refused")).status, 404);
  page.once("dialog", (dialog) => dialog.accept());
  await page.click("#delete-collection");
  await page.waitForSelector("#collection-error:not([hidden])");
  assert.equal(await page.getAttribute("#collection-error", "data-code"), "forbidden");
  assert.equal((await apiCall("/v1/collections/other")).status, 200);
  await shot("create-forbidden.png", { fullPage: true });
});

test("with the admin key a collection is created with the settings chosen, the others the defaults, and shown", async () => {
  await page.fill("#api-key", ADMIN_KEY);
  await page.press("#api-key", "Enter");
  await page.fill("#new-collection-form [name=new-name]", "made-here");
  await page.click("#new-collection-form summary");
  await page.fill("#new-collection-form [name=persistence]", "0.12");
  await page.selectOption("#new-collection-form [name=ranking]", "rcu");
  await page.click("#create-collection");
  await waitForCollection("made-here");
  assert.equal(await page.isVisible("#create-error"), false);
  assert.equal(await page.inputValue("#collection"), "made-here");
  const made = await apiGet("/v1/collections/made-here");
  assert.equal(made.models, 0);
  assert.equal(made.settings.persistence, 0.12);
  assert.equal(made.settings.ranking, "rcu");
  assert.equal(made.settings.feature_radius, 0.1, "a setting left empty has the daemon's default");
  await page.click("#collection-details summary");
  const shown = await page.$$eval("#collection-settings tr", (rows) =>
    Object.fromEntries(rows.map((r) => [r.dataset.setting, r.querySelector("td").textContent])));
  assert.deepEqual(shown, Object.fromEntries(Object.entries(made.settings).map(([k, v]) => [k, String(v)])));
  assert.equal(await page.isVisible("#match-view"), false, "the views of the previous collection went");
  await shot("collection-created.png");
});

test("several files uploaded at once go through an import with a progress bar, and are then listed (a broken one reported)", async () => {
  const good = ["cat2", "dog2", "horse6", "wolf2"];
  await watchProgress(page, "#mesh-import .import-progress");
  const file = (name, buffer) => ({ name, mimeType: "application/octet-stream", buffer });
  const files = [...good.map((name) => file(`${name}.off`, readFileSync(toscaMesh(name)))),
    file("broken.off", readFileSync(toscaMesh("cat5")).subarray(0, 4000))];
  await page.setInputFiles("#mesh-import .import-files", files);
  await page.waitForSelector("#mesh-import .import-progress[data-phase=done]");
  const states = await progressSeen(page, "#mesh-import .import-progress");
  assert.deepEqual(phasesInOrder(states), ["uploading", "storing", "done"]);
  assert.equal(states.filter((s) => s.phase === "uploading").at(-1).value, 1, "every byte went up");
  assert.equal(states.filter((s) => s.phase === "storing").at(-1).value, 1, "every file was taken");
  assert.equal(await page.textContent("#mesh-import .progress-text"), "made-here: 4 of 5 stored, 1 failed");
  assert.match(await page.textContent("#mesh-import .import-report"), /^broken: mesh_/);
  await page.waitForFunction((n) => document.querySelectorAll("#model-browser li.model").length === n &&
    document.querySelector("#model-browser .models").dataset.state === "drawn", good.length);
  const listed = await apiGet("/v1/collections/made-here/models");
  assert.deepEqual(listed.results.map((m) => m.id), good, "ids are the files' names without extension");
  assert.deepEqual(await ids("#model-browser li.model"), good);
  await assertThumbnailsLoaded("#model-browser");
  assert.match(await page.textContent("#collection-summary"), /^4 models/);
  await shotOf("#collection-panel", "import-done.png");
});

test("an import follows only its own task: a report of another collection's task is an error", async () => {
  // As a daemon that gave the task's id to another import would answer; the mesh fails, so the
  // collection is left as it was.
  await page.route("**/v1/tasks/*", async (route) => {
    const answer = await route.fetch();
    await route.fulfill({ response: answer, json: { ...(await answer.json()), collection: "another" } });
  });
  const broken = { name: "broken.off", mimeType: "application/octet-stream", buffer: readFileSync(toscaMesh("cat5")).subarray(0, 4000) };
  await page.setInputFiles("#mesh-import .import-files", [broken]);
  await page.waitForSelector("#mesh-import .import-error:not([hidden])");
  assert.equal(await page.getAttribute("#mesh-import .import-error", "data-code"), "task_mismatch");
  assert.match(await page.textContent("#mesh-import .import-error"), /another task .*"another"/);
  await page.unroute("**/v1/tasks/*");
  await page.waitForFunction(() => !document.querySelector("#mesh-import .import-files").disabled);
});

test("deleting a model asks first, then it is gone from the list and from the API", async () => {
  let asked = "";
  page.once("dialog", (dialog) => {
    asked = dialog.message();
    dialog.accept();
  });
  await page.click('#model-browser li.model[data-id="dog2"] .delete');
  await page.waitForFunction(() => !document.querySelector('#model-browser li.model[data-id="dog2"]') &&
    document.querySelector("#model-browser .models").dataset.state === "drawn");
  assert.match(asked, /dog2/);
  assert.deepEqual(await ids("#model-browser li.model"), ["cat2", "horse6", "wolf2"]);
  assert.equal((await apiCall("/v1/collections/made-here/models/dog2")).status, 404);
  await page.waitForFunction(() => document.querySelector("#collection-summary").textContent.startsWith("3 models"));
  await shotOf("#collection-panel", "model-deleted.png");
});

test("deleting the collection asks first, then it is gone from the picker and from the API; the key was stored nowhere", async () => {
  page.once("dialog", (dialog) => dialog.accept());
  await page.click("#delete-collection");
  await page.waitForFunction(() => ![...document.querySelector("#collection").options].some((o) => o.value === "made-here"));
  assert.equal((await apiCall("/v1/collections/made-here")).status, 404);
  const now = await page.inputValue("#collection");
  assert.notEqual(now, "made-here");
  await waitForCollection(now);
  assert.equal(await page.isVisible("#collection-error"), false);
  const stored = await page.evaluate(() => [localStorage.length, sessionStorage.length, document.cookie]);
  assert.deepEqual(stored, [0, 0, ""]);
  await shot("collection-deleted.png");
});
