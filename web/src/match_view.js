// Query and result side by side (the paper's figures 6 and 7): matched charts in the same colour
// on both, unmatched charts grey, and a legend of the matched pairs with their distances.
import { chartMesh } from "./chart_mesh.js";
import { cssColour, pairColour } from "./chart_colours.js";
import { matchColours } from "./match_colours.js";
import { MeshView } from "./mesh_view.js";

export class MatchView {
  constructor(renderer, section) {
    this.renderer = renderer;
    this.section = section;
    this.views = [];
  }

  show(queryGeometry, model, result) {
    for (const v of this.views) v.dispose();
    const colours = matchColours(result.matches);
    const $ = (selector) => this.section.querySelector(selector);
    this.section.hidden = false;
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
