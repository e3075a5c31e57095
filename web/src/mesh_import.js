// Many mesh files into the collection at once (admin key): sent as imports (POST .../import,
// multipart, then its task followed until done), in batches small enough for the daemon's body
// limit. One bar shows the bytes going up, then the models stored; failures are listed by id.
import { wireDropZone } from "./drop_zone.js";
import { ApiError } from "./api_error.js";
import { clearError, showError } from "./error_line.js";
import { percent, ProgressLine } from "./progress_line.js";

const BATCH_FILES = 200, BATCH_BYTES = 32 * 1024 * 1024;  // --max-body is 64 MiB by default
const POLL_MS = 300;

export class MeshImport {
  constructor({ api, element, onImported }) {
    this.api = api;
    this.element = element;
    this.onImported = onImported;
    this.collection = "";
    this.progress = new ProgressLine(element.querySelector(".import-progress"));
    this.running = false;
    wireDropZone(this.#part(".import-zone"), this.#part(".import-files"), (files) => this.import(files));
  }

  setCollection(name) {
    this.collection = name;
  }

  async import(files) {
    if (!files.length || this.running) return;
    const collection = this.collection, error = this.#part(".import-error"), report = this.#part(".import-report");
    clearError(error);
    report.replaceChildren();
    this.running = true;
    this.#part(".import-files").disabled = true;
    const totals = { files: files.length, bytes: files.reduce((n, f) => n + f.size, 0), sent: 0, stored: 0, failed: 0 };
    try {
      for (const batch of batches(files)) {
        const task = await this.api.importMeshes(collection, batch, { onProgress: (p) => this.#uploading(totals, p) });
        totals.sent += batch.reduce((n, f) => n + f.size, 0);
        const ended = await this.#follow(task, totals);
        totals.stored += ended.done;
        totals.failed += ended.failed;
        report.append(...ended.failures.map(failureItem));
      }
      this.progress.set("done", `${collection}: ${totals.stored} of ${totals.files} stored, ${totals.failed} failed`, 1);
    } catch (failure) {
      this.progress.hide();
      showError(error, failure);
    } finally {
      this.running = false;
      this.#part(".import-files").disabled = false;
      await this.onImported(collection);
    }
  }

  #uploading(totals, { phase, loaded }) {
    if (phase !== "uploading") return;
    const fraction = (totals.sent + loaded) / totals.bytes;
    this.progress.set("uploading", `uploading ${totals.files} files (${(totals.bytes / 1e6).toFixed(1)} MB): ${percent(fraction)}`, fraction);
  }

  // Polls the task until it has ended; its models count as they are committed. A report of
  // another task than the one started (another id, collection or total) is not taken for it.
  async #follow(task, totals) {
    const started = task;
    for (;;) {
      const settled = totals.stored + totals.failed + task.done + task.failed;
      this.progress.set("storing", `analysed and stored ${totals.stored + task.done} of ${totals.files}` +
        (totals.failed + task.failed ? `, ${totals.failed + task.failed} failed` : ""), settled / totals.files);
      if (task.state !== "running") return task;
      await new Promise((resolve) => setTimeout(resolve, POLL_MS));
      task = await this.api.task(task.id);
      const other = ["id", "collection", "total"].find((key) => task[key] !== started[key]);
      if (other) {
        throw new ApiError(200, "task_mismatch", `the daemon answered for another task than the import started ` +
          `(its ${other} is ${JSON.stringify(task[other])}, not ${JSON.stringify(started[other])})`);
      }
    }
  }

  #part(selector) {
    return this.element.querySelector(selector);
  }
}

// Files in order, cut into batches of at most BATCH_FILES files and BATCH_BYTES (a larger file
// goes alone).
function batches(files) {
  const out = [];
  let current = [], bytes = 0;
  for (const file of files) {
    if (current.length && (current.length === BATCH_FILES || bytes + file.size > BATCH_BYTES)) {
      out.push(current);
      current = [];
      bytes = 0;
    }
    current.push(file);
    bytes += file.size;
  }
  if (current.length) out.push(current);
  return out;
}

function failureItem(failure) {
  const item = document.createElement("li");
  item.className = "failure";
  item.dataset.code = failure.code;
  item.textContent = `${failure.id}: ${failure.code}: ${failure.message}`;
  return item;
}
