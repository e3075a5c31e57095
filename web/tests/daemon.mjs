// The real daemon for the browser tests: `reebdex index` puts real TOSCA meshes into a temporary
// SQLite file, `reebdex serve` serves it (and the built page) on a free loopback port.
import { execFileSync, spawn } from "node:child_process";
import { mkdirSync, mkdtempSync, rmSync, symlinkSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";

const here = dirname(fileURLToPath(import.meta.url));
const repo = resolve(here, "..", "..");

export const paths = {
  binary: process.env.REEBDEX_BINARY ?? join(repo, "build", "reebdex"),
  webRoot: process.env.REEBDEX_WEB_ROOT ?? join(repo, "build", "web"),
  shared: process.env.REEBDEX_SHARED_DIR ?? resolve(repo, "..", "shared"),
  artefacts: process.env.REEBDEX_WEB_ARTEFACTS ?? join(repo, "build", "web-test-artefacts"),
};
export const toscaMesh = (name) => join(paths.shared, "datasets", "tosca5k", "meshes", `${name}.off`);

// `reebdex index` of TOSCA meshes (names) with their labels into `collection` of the index `db`.
export function indexMeshes(db, collection, meshes) {
  execFileSync(paths.binary, ["index", "--db", db, "--collection", collection, "--labels",
    join(paths.shared, "datasets", "tosca5k", "labels.csv"), ...meshes.map(toscaMesh)], { stdio: "ignore" });
}

// A real part of a TOSCA mesh, as the partial benchmark makes its queries: `reebdex cut-parts`
// over a folder of links to `meshes` (with their labels) cuts one open part of each. Resolves
// the part of `of` (OUT/of-part0.off); `dir` is made and holds everything.
export function cutPart(dir, meshes, of) {
  const input = join(dir, "meshes"), out = join(dir, "parts");
  mkdirSync(input, { recursive: true });
  for (const name of meshes) symlinkSync(toscaMesh(name), join(input, `${name}.off`));
  const labels = join(dir, "labels.csv");
  writeFileSync(labels, ["file,class", ...meshes.map((name) => `${name}.off,${name.replace(/_?\d+$/, "")}`)].join("\n") + "\n");
  execFileSync(paths.binary, ["cut-parts", input, "--labels", labels, "--out", out, "--parts", "1"], { stdio: "ignore" });
  return join(out, `${of}-part0.off`);
}

// Indexes `meshes` (names of TOSCA files) into collection `collection`, or runs `fill(db)` to
// make the index, then serves it with `env` (keys). Resolves to {url, stop}. The daemon's log
// goes to this stderr when REEBDEX_DAEMON_LOG is set.
export async function startDaemon({ collection = "tosca", meshes = [], fill, env = {} }) {
  const dir = mkdtempSync(join(tmpdir(), "reebdex-web-"));
  const db = join(dir, "index.sqlite3");
  if (fill) fill(db);
  else indexMeshes(db, collection, meshes);
  const child = spawn(paths.binary, ["serve", "--db", db, "--listen", "127.0.0.1:0", "--web-root", paths.webRoot],
    { env: { ...process.env, ...env }, stdio: ["ignore", "pipe", process.env.REEBDEX_DAEMON_LOG ? "inherit" : "ignore"] });
  const port = await new Promise((resolvePort, reject) => {
    let out = "";
    child.stdout.on("data", (chunk) => {
      out += chunk;
      const m = out.match(/listening on [^\s]*:(\d+)/);
      if (m) resolvePort(Number(m[1]));
    });
    child.on("exit", (code) => reject(new Error(`reebdex serve exited with ${code}`)));
  });
  const stop = async () => {
    const exited = new Promise((r) => child.once("exit", r));
    child.kill("SIGTERM");
    await exited;
    rmSync(dir, { recursive: true, force: true });
  };
  return { url: `http://127.0.0.1:${port}`, stop };
}
