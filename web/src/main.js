// The page: key field, collection and model pickers, a mesh dropped or chosen -> ranked results
// with thumbnails, a result -> the match view or its chart view. State lives in this module
// only; the key is never stored outside page memory.
import { ApiClient } from "./api_client.js";
import { MatchView } from "./match_view.js";
import { ModelCache } from "./model_cache.js";
import { ModelView } from "./model_view.js";
import { drawThumbnail, showResults } from "./results_list.js";
import { SharedRenderer } from "./shared_renderer.js";

const MODELS_LISTED = 200;
const $ = (selector) => document.querySelector(selector);

const api = new ApiClient();
const cache = new ModelCache(api);
let renderer = null;
let matchView = null, modelView = null;
let lastSearch = null;  // {collection, query: geometry}

function status(text, isError = false) {
  $("#status").textContent = text;
  $("#status").className = isError ? "error" : "";
}

function collection() {
  return $("#collection").value;
}

async function loadCollections() {
  try {
    const { collections } = await api.collections();
    const picker = $("#collection"), previous = picker.value;
    picker.replaceChildren(...collections.map((c) => new Option(`${c.name} (${c.models})`, c.name)));
    if (collections.some((c) => c.name === previous)) picker.value = previous;
    status(collections.length ? "" : "no collections yet");
    await loadModels();
  } catch (error) {
    status(error.message, true);
  }
}

async function loadModels() {
  if (!collection()) return;
  const { results, total } = await api.models(collection(), MODELS_LISTED);
  const picker = $("#model-picker");
  picker.replaceChildren(new Option(total > MODELS_LISTED ? `first ${MODELS_LISTED} of ${total}` : "choose", ""),
    ...results.map((m) => new Option(m.label ? `${m.id} (${m.label})` : m.id, m.id)));
  $("#model-view").hidden = false;
}

async function search(file) {
  if (!file || !collection()) return;
  const started = performance.now();
  status(`searching ${collection()} for ${file.name}…`);
  document.body.dataset.search = "running";
  try {
    const k = Math.max(1, Math.min(100, Number($("#k").value) || 10));
    const answer = await api.search(collection(), file, k);
    lastSearch = { collection: collection(), query: answer.query.geometry };
    const canvases = showResults($("#results"), answer.results, { onCompare: compare, onCharts: showModel });
    document.body.dataset.search = "shown";
    document.body.dataset.resultsMs = (performance.now() - started).toFixed(1);
    status(`${answer.results.length} results in ${answer.timings_ms.total.toFixed(0)} ms (query: ${answer.query.charts} charts)`);
    await Promise.all(answer.results.map(async (result, i) => {
      const model = await cache.charts(lastSearch.collection, result.id);
      drawThumbnail(renderer, canvases[i], model, result);
    }));
    document.body.dataset.search = "drawn";
    document.body.dataset.drawnMs = (performance.now() - started).toFixed(1);
  } catch (error) {
    document.body.dataset.search = "failed";
    status(error.message, true);
  }
}

async function compare(result) {
  try {
    const model = await cache.charts(lastSearch.collection, result.id);
    matchView.show(lastSearch.query, model, result);
    $("#match-view").scrollIntoView({ behavior: "smooth" });
  } catch (error) {
    status(error.message, true);
  }
}

async function showModel(id) {
  if (!id) return;
  try {
    $("#model-view").dataset.state = "loading";
    modelView.show(await cache.charts(collection(), id));
    $("#model-picker").value = id;
  } catch (error) {
    status(error.message, true);
  }
}

function wireFileInputs() {
  $("#mesh-file").addEventListener("change", (e) => search(e.target.files[0]));
  const zone = $("#drop-zone");
  zone.addEventListener("dragover", (e) => {
    e.preventDefault();
    zone.classList.add("over");
  });
  zone.addEventListener("dragleave", () => zone.classList.remove("over"));
  zone.addEventListener("drop", (e) => {
    e.preventDefault();
    zone.classList.remove("over");
    search(e.dataTransfer.files[0]);
  });
}

function start() {
  try {
    renderer = new SharedRenderer();
  } catch (error) {
    status(`no WebGL in this browser: ${error.message}`, true);
    return;
  }
  matchView = new MatchView(renderer, $("#match-view"));
  modelView = new ModelView(renderer, $("#model-view"));
  $("#api-key").addEventListener("change", (e) => {
    api.key = e.target.value.trim();
    loadCollections();
  });
  $("#collection").addEventListener("change", loadModels);
  $("#model-picker").addEventListener("change", (e) => showModel(e.target.value));
  wireFileInputs();
  loadCollections().then(() => (document.body.dataset.ready = "true"));
}

start();
