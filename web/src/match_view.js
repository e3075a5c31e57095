// Query and result side by side (the paper's figures 6 and 7): matched charts in the same colour
// on both, unmatched charts grey, and a legend of the matched pairs with their distances.
import { chartMesh } from "./chart_mesh.js";
import { cssColour, pairColour } from "./chart_colours.js";
import { matchColours } from "./match_colours.js";
import { blankCanvas, MeshView } from "./mesh_view.js";
import { clearError, showError } from "./error_line.js";

export class MatchView {
  constructor(renderer, section) {
    this.renderer = renderer;
    this.section = section;
    this.views = [];
  }

  // Shown at once while the result's charts are fetched, so that it can be scrolled into sight.
  loading(result) {
    this.#dispose();
    this.section.hidden = false;
    this.section.dataset.state = "loading";
    this.section.dataset.id = result.id;
    clearError(this.section.querySelector("#match-error"));
    this.section.querySelector("#match-title").textContent = `${result.id} (loading its charts…)`;
    this.section.querySelector("#match-legend").replaceChildren();
  }

  failed(error) {
    this.section.dataset.state = "failed";
    showError(this.section.querySelector("#match-error"), error);
  }

  clear() {
    this.#dispose();
    this.section.hidden = true;
    delete this.section.dataset.state;
    delete this.section.dataset.id;
  }

  #dispose() {
    for (const v of this.views) v.dispose();
    this.views = [];
    for (const canvas of this.section.querySelectorAll("canvas")) blankCanvas(canvas);
  }

  show(queryGeometry, model, result) {
    this.#dispose();
    const colours = matchColours(result.matches);
    const $ = (selector) => this.section.querySelector(selector);
    this.section.hidden = false;
    this.section.dataset.id = result.id;
    $("#match-title").textContent = `${result.id} (distance ${result.distance.toFixed(4)})`;
    $("#match-result-caption").textContent = `${result.id}${result.label ? ` (${result.label})` : ""}`;
    this.views = [
      new MeshView(this.renderer, $("#match-query"), chartMesh(queryGeometry, colours.query), { interactive: true }),
      new MeshView(this.renderer, $("#match-result"), chartMesh(model.geometry, colours.model), { interactive: true }),
    ];
    const legend = $("#match-legend");
    legend.replaceChildren(
      ...result.matches.map((m, k) => {
        const item = document.createElement("li");
        item.className = "pair";
        item.dataset.queryChart = m.query_chart;
        item.dataset.modelChart = m.model_chart;
        const type = queryGeometry.chart_types[m.query_chart] ?? "";
        item.innerHTML = `<span class="swatch" style="background:${cssColour(pairColour(k))}"></span>`;
        item.append(`query ${m.query_chart} ↔ ${m.model_chart} ${type}, ${m.distance.toFixed(4)}`);
        return item;
      }),
    );
    this.section.dataset.state = "ready";
  }
}
