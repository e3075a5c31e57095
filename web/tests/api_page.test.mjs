// The API reference page (web/api.html) in Debian's chromium against the real daemon: it draws
// every operation of the contract the daemon serves (GET /v1/openapi.json), without a key, one
// article per method and path, with the search's filter parameters listed.
import { test } from "node:test";
import assert from "node:assert/strict";
import { mkdirSync } from "node:fs";
import { join } from "node:path";
import { launchChromium } from "./browser.mjs";
import { paths, startDaemon } from "./daemon.mjs";

test("the API page lists every operation of the served contract", async () => {
  const daemon = await startDaemon({ meshes: ["cat0"], env: { REEBDEX_ADMIN_KEY: "a".repeat(32), REEBDEX_SEARCH_KEY: "s".repeat(32) } });
  const browser = await launchChromium();
  try {
    const contract = await (await fetch(`${daemon.url}/v1/openapi.json`)).json();
    const expected = [];
    for (const [path, item] of Object.entries(contract.paths))
      for (const method of Object.keys(item)) if (method !== "parameters") expected.push(`${method.toUpperCase()} ${path}`);
    const page = await browser.newPage();
    await page.goto(`${daemon.url}/web/api.html`);
    await page.waitForSelector("article.operation");
    const drawn = await page.$$eval("article.operation", (all) => all.map((a) => `${a.dataset.method} ${a.dataset.path}`));
    assert.deepEqual(drawn.sort(), expected.sort());
    const search = await page.$eval('article[data-method="POST"][data-path="/v1/collections/{collection}/search"]', (a) => a.textContent);
    for (const parameter of ["offset", "label", "filter", "k"]) assert.match(search, new RegExp(`\\b${parameter}\\b`));
    mkdirSync(paths.artefacts, { recursive: true });
    await page.screenshot({ path: join(paths.artefacts, "api-page.png"), fullPage: true });
  } finally {
    await browser.close();
    await daemon.stop();
  }
});
