// The page: the key, the collection picker, and the panels: search (search_panel.js), the
// chosen collection (collection_panel.js), a new collection (new_collection_form.js), the match
// view and a model's chart view. Switching collection clears every view of the previous one;
// answers that arrive for a collection no longer shown are dropped. The key is never stored
// outside page memory (api_client.js).
import { ApiClient } from "./api_client.js";
import { errorText } from "./api_error.js";
import { CollectionPanel } from "./collection_panel.js";
import { MatchView } from "./match_view.js";
import { ModelCache } from "./model_cache.js";
import { ModelView } from "./model_view.js";
import { NewCollectionForm } from "./new_collection_form.js";
import { SearchPanel } from "./search_panel.js";
import { SharedRenderer } from "./shared_renderer.js";

const $ = (selector) => document.querySelector(selector);

const api = new ApiClient();
const cache = new ModelCache(api);
let matchView, modelView, searchPanel, collectionPanel;
let shown = { name: "" };  // replaced on every switch: what an answer was asked for is still shown?

function status(text, isError = false) {
  $("#status").textContent = text;
  $("#status").className = isError ? "error" : "";
}

// Fills the picker; selects `choose` if given, else keeps the current choice if it still exists.
async function loadCollections(choose) {
  const picker = $("#collection");
  try {
    const { collections } = await api.collections();
    const wanted = choose ?? picker.value;
    picker.replaceChildren(...collections.map((c) => new Option(`${c.name} (${c.models})`, c.name)));
    if (collections.some((c) => c.name === wanted)) picker.value = wanted;
    status(collections.length ? "" : "no collections yet: create one below (admin key)");
    const chosen = collections.find((c) => c.name === picker.value) ?? null;
    if ((chosen?.name ?? "") !== shown.name) await switchCollection(chosen);
    else if (chosen) collectionPanel.describe(chosen);
  } catch (error) {
    picker.replaceChildren();
    status(errorText(error), true);
    await switchCollection(null);
  }
}

async function switchCollection(collection) {
  shown = { name: collection?.name ?? "" };
  searchPanel.setCollection(shown.name);
  matchView.clear();
  modelView.clear();
  await collectionPanel.open(collection);
}

function isShown(visit) {
  return visit === shown;
}

async function compare(result) {
  const visit = shown, search = searchPanel.last;
  matchView.loading(result);
  $("#match-view").scrollIntoView({ behavior: "smooth", block: "start" });
  try {
    if (!search.query) throw new Error("the query was too large to send back for drawing");
    const model = await cache.charts(search.collection, result.id);
    if (isShown(visit) && searchPanel.last === search) matchView.show(search.query, model, result, search.mode, search.weights);
  } catch (error) {
    if (isShown(visit) && searchPanel.last === search) matchView.failed(error);
  }
}

async function showModel(id) {
  const visit = shown, collection = shown.name;
  modelView.loading(collection, id);
  $("#model-view").scrollIntoView({ behavior: "smooth", block: "start" });
  try {
    const model = await cache.charts(collection, id);
    if (isShown(visit) && modelView.shows(collection, id)) modelView.show(model);
  } catch (error) {
    if (isShown(visit) && modelView.shows(collection, id)) modelView.failed(error);
  }
}

function modelDeleted(collection, id) {
  cache.forget(collection, id);
  if (modelView.shows(collection, id)) modelView.clear();
  if ($("#match-view").dataset.id === id) matchView.clear();
  return loadCollections();
}

function imported(collection) {
  cache.forget(collection);  // an import replaces models of the same id
  return collection === shown.name ? Promise.all([loadCollections(), collectionPanel.browser.load()]) : loadCollections();
}

function start() {
  let renderer;
  try {
    renderer = new SharedRenderer();
  } catch (error) {
    status(`no WebGL in this browser: ${error.message}`, true);
    return;
  }
  matchView = new MatchView(renderer, $("#match-view"));
  modelView = new ModelView(renderer, $("#model-view"));
  searchPanel = new SearchPanel({ api, renderer, section: $("#search-panel"),
    onStart: () => matchView.clear(), onCompare: compare, onCharts: showModel });
  collectionPanel = new CollectionPanel({
    api, section: $("#collection-panel"), onCharts: showModel, onModelDeleted: modelDeleted, onImported: imported,
    onDeleted: () => loadCollections(),
  });
  new NewCollectionForm({ api, form: $("#new-collection-form"), onCreated: (name) => loadCollections(name) });
  $("#api-key").addEventListener("change", (e) => {
    api.key = e.target.value.trim();
    loadCollections();
  });
  $("#collection").addEventListener("change", () => loadCollections($("#collection").value));
  loadCollections().then(() => (document.body.dataset.ready = "true"));
}

start();
