// The colours of a match (the paper's figures 6 and 7): matched pair k in pairColour(k) on both
// sides, everything else grey.
import { pairColour, UNMATCHED } from "./chart_colours.js";

// matches: [{query_chart, model_chart, distance}] -> {query, model}: chart id -> Color functions.
export function matchColours(matches) {
  const query = new Map(), model = new Map();
  matches.forEach((m, k) => {
    query.set(m.query_chart, pairColour(k));
    model.set(m.model_chart, pairColour(k));
  });
  return {
    query: (chart) => query.get(chart) ?? UNMATCHED,
    model: (chart) => model.get(chart) ?? UNMATCHED,
  };
}
