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
