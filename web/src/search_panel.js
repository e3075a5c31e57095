// The search panel: a mesh dropped or chosen is uploaded (a bar while it goes up, then
// "analysing… N s" while the daemon works), then the query as the daemon analysed it and the
// ranked results with their stored thumbnails. The mesh is searched as a whole shape (global, the
// default) or as a part of a shape (partial: the models that contain it); the choice stays for
// the next searches and across collections. An error shows here and takes the old results away;
// a new search or another collection drops the one running.
import { wireDropZone } from "./drop_zone.js";
import { clearError, showError } from "./error_line.js";
import { percent, ProgressLine } from "./progress_line.js";
import { QueryView } from "./query_view.js";
import { weightsText } from "./distance_parts.js";
import { showResults } from "./results_list.js";
import { ThumbnailImages } from "./thumbnail_images.js";

export class SearchPanel {
  // onStart: a new search begins (views of the previous query are stale).
  constructor({ api, renderer, section, onStart, onCompare, onCharts }) {
    this.api = api;
    this.section = section;
    this.onStart = onStart;
    this.handlers = { onCompare, onCharts };
    this.queryView = new QueryView(renderer, this.#part("#query-view"));
    this.progress = new ProgressLine(this.#part("#search-progress"));
    this.thumbnails = new ThumbnailImages(api);
    this.collection = "";
    this.running = null;  // {aborter, ticker} of the search in flight
    this.last = null;  // {collection, query: geometry, mode, weights} of the results shown
    wireDropZone(this.#part("#drop-zone"), this.#part("#mesh-file"), (files) => this.search(files[0]));
  }

  // Another collection: nothing of the previous one stays.
  setCollection(name) {
    this.collection = name;
    this.clear();
  }

  clear() {
    this.#stopClock();
    this.running?.aborter.abort();  // the daemon abandons the analysis of a client gone
    this.running = null;
    this.last = null;
    this.thumbnails.replace();
    this.#part("#results").replaceChildren();
    delete this.#part("#results").dataset.mode;
    this.#part("#results-heading").hidden = true;
    this.#part("#results-weights").hidden = true;
    this.queryView.clear();
    this.progress.hide();
    clearError(this.#part("#search-error"));
    delete document.body.dataset.search;
  }

  async search(file) {
    if (!file) return;
    this.clear();
    this.onStart();
    if (!this.collection) return showError(this.#part("#search-error"), new Error("choose a collection first"));
    const run = { aborter: new AbortController(), ticker: null, collection: this.collection, mode: this.#mode() };
    this.running = run;
    const started = performance.now();
    document.body.dataset.search = "running";
    try {
      const answer = await this.#ask(run, file);
      if (this.running !== run) return;
      this.#stopClock();
      await this.#show(run, file, answer, started);
      if (this.running !== run) return;
      document.body.dataset.search = "drawn";
      document.body.dataset.drawnMs = (performance.now() - started).toFixed(1);
    } catch (error) {
      if (this.running !== run) return;  // dropped on purpose
      this.#stopClock();
      this.progress.hide();
      document.body.dataset.search = "failed";
      showError(this.#part("#search-error"), error);
    }
  }

  // With the query's geometry; a query too large to send it for is asked again without.
  async #ask(run, file) {
    const k = Math.max(1, Math.min(100, Number(this.#part("#k").value) || 10));
    const options = { mode: run.mode, onProgress: (p) => this.#onProgress(run, file, p), signal: run.aborter.signal };
    try {
      return await this.api.search(run.collection, file, k, options);
    } catch (error) {
      if (error.code !== "geometry_too_large") throw error;
      return this.api.search(run.collection, file, k, { ...options, geometry: false });
    }
  }

  // "whole shape" (global) or "part of a shape" (partial), as chosen when the search starts.
  #mode() {
    return this.section.querySelector("input[name=search-mode]:checked")?.value === "partial" ? "partial" : "global";
  }

  #onProgress(run, file, { phase, loaded, total }) {
    if (this.running !== run) return;
    if (phase === "uploading") {
      const fraction = total ? loaded / total : 0;
      this.progress.set("uploading", `uploading ${file.name} (${megabytes(total)}): ${percent(fraction)}`, fraction);
    } else if (phase === "waiting" && !run.ticker) {
      const since = performance.now();
      const tick = () => this.progress.set("analysing",
        `analysing ${file.name} on the daemon… ${Math.floor((performance.now() - since) / 1000)} s`);
      tick();
      run.ticker = setInterval(tick, 250);
    } else if (phase === "receiving" && total) {
      this.#stopClock();
      this.progress.set("receiving", `receiving the answer: ${percent(loaded / total)}`, loaded / total);
    }
  }

  // The results first (their thumbnails are fetched meanwhile), then, once they are painted,
  // the query's 3D view, which takes a moment to draw. The mode is the answer's own (a global
  // answer may not name it).
  async #show(run, file, answer, started) {
    const mode = answer.mode === "partial" ? "partial" : "global";
    this.last = { collection: run.collection, query: answer.query.geometry ?? null, mode, weights: answer.weights };
    const heading = this.#part("#results-heading");
    heading.textContent = mode === "partial" ? "models containing the part" : "most similar models";
    heading.dataset.mode = mode;
    heading.hidden = false;
    const weights = this.#part("#results-weights");
    weights.textContent = answer.weights ? `ranked with ${weightsText(answer.weights)}` : "";
    weights.hidden = !answer.weights;
    this.#part("#results").dataset.mode = mode;
    showResults(this.#part("#results"), answer.results, this.handlers);
    document.body.dataset.search = "shown";
    document.body.dataset.resultsMs = (performance.now() - started).toFixed(1);
    const t = answer.timings_ms;
    this.progress.set("done", `${answer.results.length} results in ${t.total.toFixed(0)} ms ` +
      `(analysis ${t.analysis.toFixed(0)} ms) from ${run.collection}`, 1);
    const thumbnails = this.#fillThumbnails(run.collection, answer.results);
    await afterPaint();
    if (this.running === run) this.queryView.show(file.name, answer.query);
    await thumbnails;
  }

  #fillThumbnails(collection, results) {
    const images = [...this.#part("#results").querySelectorAll("img.thumbnail")];
    return Promise.all(images.map((img, i) => this.thumbnails.show(img, collection, results[i].id)));
  }

  // Stops the "analysing" clock.
  #stopClock() {
    if (!this.running) return;
    clearInterval(this.running.ticker);
    this.running.ticker = null;
  }

  #part(selector) {
    return this.section.querySelector(selector);
  }
}

function afterPaint() {
  return new Promise((resolve) => requestAnimationFrame(() => setTimeout(resolve, 0)));
}

function megabytes(bytes) {
  return `${(bytes / 1e6).toFixed(bytes < 1e7 ? 1 : 0)} MB`;
}
