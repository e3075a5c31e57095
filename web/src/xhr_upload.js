// A request whose body is sent with XMLHttpRequest, because fetch reports no upload progress.
// onProgress({phase, loaded, total}) hears "uploading" (bytes sent), then "waiting" once the body
// is sent (the daemon is working), then "receiving" (bytes of the answer). `signal` aborts it.
import { ApiError } from "./api_error.js";

export function sendWithProgress(method, url, body, { headers = {}, onProgress = () => {}, signal } = {}) {
  return new Promise((resolve, reject) => {
    const xhr = new XMLHttpRequest();
    xhr.open(method, url);
    for (const [name, value] of Object.entries(headers)) xhr.setRequestHeader(name, value);
    xhr.upload.onprogress = (e) => onProgress({ phase: "uploading", loaded: e.loaded, total: e.total });
    xhr.upload.onload = () => onProgress({ phase: "waiting" });
    xhr.onprogress = (e) => onProgress({ phase: "receiving", loaded: e.loaded, total: e.lengthComputable ? e.total : 0 });
    xhr.onload = () => {
      const answer = parseJson(xhr.responseText);
      if (xhr.status >= 200 && xhr.status < 300) resolve(answer);
      else reject(ApiError.fromAnswer(xhr.status, answer));
    };
    xhr.onerror = () => reject(new ApiError(0, "network_error", "the daemon could not be reached"));
    xhr.onabort = () => reject(new ApiError(0, "aborted", "the request was cancelled"));
    signal?.addEventListener("abort", () => xhr.abort(), { once: true });
    xhr.send(body);
    if (signal?.aborted) xhr.abort();
  });
}

function parseJson(text) {
  try {
    return JSON.parse(text);
  } catch {
    return null;
  }
}
