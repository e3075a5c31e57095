// The parts a result's distance is made of (docs/api.md, Ranking terms and weights): the Reeb
// charts' matching, the spectra's distance and the panoramic views' (the rigid term), each left
// out when the model has none, and the weights the search fused them with.
const TERMS = [
  { name: "rcu", shown: "rcu" },
  { name: "spectral", shown: "spectral" },
  { name: "rigid", shown: "rigid" },
];

// [{name, shown, value}] of the parts the result has.
export function distanceParts(result) {
  return TERMS.filter((t) => result[t.name] != null).map((t) => ({ ...t, value: result[t.name] }));
}

// "rcu 0.1234 · spectral 0.5678 · rigid 0.0123"
export function partsText(result) {
  return distanceParts(result).map((p) => `${p.shown} ${p.value.toFixed(4)}`).join(" · ");
}

// "rigid weight 0.45, spectral weight 0.95 (auto: agreement intrinsic 0.31, extrinsic 0.52 over
// 256 models)", or "(auto: 12 models, too few to measure: even)"; "" for an answer without
// weights.
export function weightsText(weights) {
  if (!weights) return "";
  const text = `rigid weight ${weights.rigid_weight.toFixed(2)}, spectral weight ${weights.spectral_weight.toFixed(2)}`;
  const a = weights.agreement;
  if (!a) return text;
  if (a.models < a.minimum) return `${text} (auto: ${a.models} models, too few to measure: even)`;
  return `${text} (auto: agreement intrinsic ${a.intrinsic.toFixed(2)}, extrinsic ` +
    `${a.extrinsic.toFixed(2)} over ${a.models} models)`;
}
