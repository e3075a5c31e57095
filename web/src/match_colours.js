// The colours of a match (the paper's figures 6 and 7): matched pair k in pairColour(k) on both
// sides, everything else grey. A partial match (the query is a part of a shape) shows where the
// part sits instead: every matched chart, on both sides, in the one MATCHED_REGION colour.
import { MATCHED_REGION, pairColour, UNMATCHED } from "./chart_colours.js";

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

// The same for a partial match: the query's matched charts and their model charts (the matched
// region) in MATCHED_REGION, the rest of the model and of the part grey.
export function regionColours(matches) {
  const query = new Set(matches.map((m) => m.query_chart));
  const model = new Set(matches.map((m) => m.model_chart));
  return {
    query: (chart) => (query.has(chart) ? MATCHED_REGION : UNMATCHED),
    model: (chart) => (model.has(chart) ? MATCHED_REGION : UNMATCHED),
  };
}
