// Bundles the page (src/main.js and three.js from node_modules) with esbuild into one folder that
// `reebdex serve --web-root` serves: index.html, style.css, app.js, and the API reference page
// (api.html, api_reference.js). Nothing is fetched at run time.
// usage: node build.mjs OUT_DIR
import { build } from "esbuild";
import { copyFileSync, mkdirSync } from "node:fs";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";

const here = dirname(fileURLToPath(import.meta.url));
const out = resolve(process.argv[2] ?? join(here, "..", "build", "web"));
mkdirSync(out, { recursive: true });
for (const [entry, bundle] of [["main.js", "app.js"], ["api_reference.js", "api_reference.js"]])
  await build({
    entryPoints: [join(here, "src", entry)],
    bundle: true,
    format: "esm",
    minify: true,
    sourcemap: false,
    target: "es2020",
    outfile: join(out, bundle),
    logLevel: "warning",
  });
for (const file of ["index.html", "api.html", "style.css"]) copyFileSync(join(here, file), join(out, file));
console.log(`web page built into ${out}`);
