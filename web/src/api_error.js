// An error answer of the daemon ({"error": {"code", "message"}}) with its HTTP status, or a
// request that got no answer at all. Shown next to the action that failed.
export class ApiError extends Error {
  constructor(status, code, message) {
    super(`${code}: ${message}`);
    this.status = status;
    this.code = code;
  }

  static fromAnswer(status, body) {
    const error = body?.error ?? { code: "http_error", message: `HTTP ${status}` };
    return new ApiError(status, error.code, error.message);
  }
}

// The text shown for an error: the daemon's own words, and for a key refused, what key it takes.
export function errorText(error) {
  if (error?.status === 401) return `${error.message}. Enter the key in the header.`;
  if (error?.status === 403 && error.code === "forbidden") return `${error.message} (the key in the header is not enough).`;
  return error?.message ?? String(error);
}
