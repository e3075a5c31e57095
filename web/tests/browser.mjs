// Debian's chromium, headless, driven by playwright-core (no browser download). WebGL runs on
// SwiftShader, chromium's software renderer; --no-sandbox because tests may run as root in a
// container.
import { chromium } from "playwright-core";

export function launchChromium() {
  return chromium.launch({
    executablePath: process.env.REEBDEX_CHROMIUM ?? "/usr/bin/chromium",
    headless: true,
    args: ["--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--ignore-gpu-blocklist"],
  });
}

// Share of a canvas's pixels that are not the page's background (#f4f4f4), and of those that
// are clearly coloured (not grey): a drawn mesh has many of both.
export async function canvasInk(page, selector) {
  return page.$eval(selector, (canvas) => {
    const data = canvas.getContext("2d").getImageData(0, 0, canvas.width, canvas.height).data;
    let ink = 0, coloured = 0;
    for (let i = 0; i < data.length; i += 4) {
      const [r, g, b] = [data[i], data[i + 1], data[i + 2]];
      if (Math.abs(r - 244) + Math.abs(g - 244) + Math.abs(b - 244) > 30) ++ink;
      if (Math.max(r, g, b) - Math.min(r, g, b) > 60) ++coloured;
    }
    const n = data.length / 4;
    return { ink: ink / n, coloured: coloured / n };
  });
}

// How a canvas's drawn pixels (not the #f4f4f4 background) are coloured: the share of them that
// are grey (the unmatched charts' colour, shaded), coloured, and, of the coloured ones, the share
// whose hue is within `tolerance` (in turns) of `hex`'s: a region in one colour has nearly all.
export async function canvasColours(page, selector, hex, tolerance = 0.05) {
  return page.$eval(selector, (canvas, [hex, tolerance]) => {
    const hue = (r, g, b) => {
      const max = Math.max(r, g, b), d = max - Math.min(r, g, b);
      const h = max === r ? (g - b) / d : max === g ? 2 + (b - r) / d : 4 + (r - g) / d;
      return ((h / 6) % 1 + 1) % 1;
    };
    const want = hue(...[1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16)));
    const data = canvas.getContext("2d").getImageData(0, 0, canvas.width, canvas.height).data;
    let ink = 0, grey = 0, coloured = 0, near = 0;
    for (let i = 0; i < data.length; i += 4) {
      const [r, g, b] = [data[i], data[i + 1], data[i + 2]];
      if (Math.abs(r - 244) + Math.abs(g - 244) + Math.abs(b - 244) <= 30) continue;
      ++ink;
      const chroma = Math.max(r, g, b) - Math.min(r, g, b);
      if (chroma < 20) ++grey;
      if (chroma > 60) {
        ++coloured;
        const distance = Math.abs(hue(r, g, b) - want);
        if (Math.min(distance, 1 - distance) <= tolerance) ++near;
      }
    }
    return { ink: ink / (data.length / 4), grey: grey / ink, coloured: coloured / ink, nearHue: near / coloured };
  }, [hex, tolerance]);
}

// Slows the page's uploads to `bytesPerSecond` (chromium's network emulation), so that an
// upload's progress can be seen on loopback; null lifts it. The emulation lasts as long as its
// DevTools session, so one session per page is kept.
const sessions = new WeakMap();
export async function throttleUploads(page, bytesPerSecond) {
  if (!sessions.has(page)) {
    const cdp = await page.context().newCDPSession(page);
    await cdp.send("Network.enable");
    sessions.set(page, cdp);
  }
  await sessions.get(page).send("Network.emulateNetworkConditions",
    { offline: false, latency: 0, downloadThroughput: -1, uploadThroughput: bytesPerSecond ?? -1 });
}

// Records every state a progress line (progress_line.js) goes through from now on: its phase,
// its bar's value (null while it only says "busy") and its words. Read them with progressSeen.
export async function watchProgress(page, selector) {
  await page.evaluate((sel) => {
    const line = document.querySelector(sel), bar = line.querySelector("progress");
    const seen = ((window.progressSeen ??= {})[sel] = []);
    const note = () => seen.push({
      phase: line.dataset.phase ?? null,
      value: bar.hasAttribute("value") ? bar.value : null,
      text: line.querySelector(".progress-text").textContent,
    });
    new MutationObserver(note).observe(line, { attributes: true, subtree: true, childList: true, characterData: true });
  }, selector);
}

export function progressSeen(page, selector) {
  return page.evaluate((sel) => window.progressSeen[sel], selector);
}

// The phases in the order first seen.
export function phasesInOrder(states) {
  return states.map((s) => s.phase).filter((p, i, all) => p && all.indexOf(p) === i);
}

// Where an element is against the viewport (a hidden one has no box: null).
export function boxInViewport(page, selector) {
  return page.$eval(selector, (element) => {
    if (!element.offsetParent && element.tagName !== "BODY") return null;
    const r = element.getBoundingClientRect();
    return { top: r.top, bottom: r.bottom, viewport: innerHeight, header: document.querySelector("header").getBoundingClientRect().bottom };
  });
}
