// The ranked results of a search: rank, stored thumbnail, id, label, distance with its parts
// (the charts' matching, the spectra's and the panoramic views' distances when the model has
// them: distance_parts.js), and buttons for the match and chart views. The thumbnails are the daemon's stored pictures: no
// analysis per result.
import { button } from "./button.js";
import { partsText } from "./distance_parts.js";
import { thumbnailImage } from "./thumbnail_images.js";

export function showResults(list, results, { onCompare, onCharts }) {
  list.replaceChildren();
  return results.map((result, rank) => {
    const item = document.createElement("li");
    item.className = "result";
    item.dataset.id = result.id;
    const img = thumbnailImage(result.id);
    const text = document.createElement("div");
    text.className = "text";
    text.innerHTML =
      `<b class="id"></b> <span class="label"></span><br><span class="distance"></span>` +
      `<br><span class="parts"></span><br>`;
    text.querySelector(".id").textContent = result.id;
    text.querySelector(".label").textContent = result.label ? `(${result.label})` : "";
    text.querySelector(".distance").textContent = `distance ${result.distance.toFixed(4)}`;
    text.querySelector(".distance").dataset.value = result.distance;
    text.querySelector(".parts").textContent = partsText(result);
    text.append(button("compare", "compare", () => onCompare(result, rank)),
      button("charts", "charts", () => onCharts(result.id)));
    item.append(img, text);
    list.append(item);
    return img;
  });
}
