"""A client for the reebdex daemon's HTTP API (`reebdex serve`), standard library only.

    from reebdex_client import Client, ReebdexError

    client = Client("http://127.0.0.1:8080", key="ADMIN-OR-SEARCH-KEY")
    client.create_collection("shapes")
    client.add_model("shapes", "meshes/cat0.off", label="cat")
    best = client.search("shapes", "query.off", k=5)["results"][0]

Every method makes one request (but `wait_for_task` and `iter_models`, which repeat one) and
returns the daemon's JSON answer as plain dicts and lists, with the names of api/openapi.yaml,
or bytes for meshes and images. An error answer raises `ReebdexError`, whose `code` is the
daemon's stable error code (branch on it) and whose `status` is the HTTP status. A daemon that
cannot be reached raises the `OSError` of urllib (`urllib.error.URLError`).

A mesh argument is a path (str or os.PathLike: the file is read, and its name is sent so that
its extension gives the format) or the bytes of a mesh (the format is then `format=`, or
recognised from the bytes).
"""

import json
import os
import time
import urllib.error
import urllib.parse
import urllib.request
import uuid

__all__ = ["Client", "ReebdexError"]


class ReebdexError(Exception):
    """An error answer of the daemon: `{"error": {"code": ..., "message": ...}}` with a status.

    `code` is stable ("collection_not_found", "mesh_not_manifold", "unauthorized", ...; the list
    is in api/openapi.yaml, components/responses/Error); `message` is for people. An answer that
    is not the daemon's JSON (a proxy's page, say) gets the code "http_error" and its text.
    """

    def __init__(self, status, code, message):
        super().__init__(f"{status} {code}: {message}")
        self.status = status
        self.code = code
        self.message = message


def _check_same_task(started, report):
    """ReebdexError "task_mismatch" unless `report` is of the task `started` describes."""
    for key in ("id", "collection", "total"):
        if key in started and report.get(key) != started[key]:
            raise ReebdexError(200, "task_mismatch",
                               f"the report read for task {started['id']} has {key} "
                               f"{report.get(key)!r}, not {started[key]!r}: it is another task's")


def _segment(name):
    """One path segment, percent-encoded ('/' too, which the daemon refuses: invalid_path)."""
    return urllib.parse.quote(str(name), safe="")


def _mesh_bytes(mesh):
    """(bytes, file name or None) of a mesh given as a path or as bytes."""
    if isinstance(mesh, (bytes, bytearray, memoryview)):
        return bytes(mesh), None
    with open(mesh, "rb") as f:
        return f.read(), os.path.basename(os.fspath(mesh))


def _strings(values):
    """A list of strings from a list, a tuple or one string (not split into characters)."""
    return [values] if isinstance(values, str) else list(values)


def _payload_text(payload):
    """A model's payload as the JSON text of `?payload=` (None: not sent)."""
    return None if payload is None else json.dumps(payload, separators=(",", ":"))


def _filter_value(value):
    """A `filter=key:value` value: a string as it is, anything else as its JSON text."""
    return value if isinstance(value, str) else json.dumps(value)


def _flag(value):
    """A boolean query parameter: "1" when set, left out otherwise."""
    return "1" if value else None


def _error_from(status, body):
    """The ReebdexError of an error answer's status and body."""
    try:
        error = json.loads(body)["error"]
        return ReebdexError(status, error["code"], error["message"])
    except (ValueError, KeyError, TypeError):
        return ReebdexError(status, "http_error", body.decode("utf-8", "replace")[:500])


class Client:
    """One daemon, reached at `url` with `key` (admin or search) sent as `Authorization: Bearer`.

    Without a key nothing is sent, which a daemon without keys (on loopback) takes everywhere.
    `timeout` is in seconds per request; a settings change reindexes the whole collection before
    it answers, so give it room on large collections.
    """

    def __init__(self, url="http://127.0.0.1:8080", key=None, timeout=120.0):
        self.url = (url if "://" in url else "http://" + url).rstrip("/")
        self.key = key
        self.timeout = timeout

    # --- requests -------------------------------------------------------------------------

    def request(self, method, path, query=None, body=None, content_type=None, headers=None):
        """Sends one request and returns (status, headers, body bytes); raises ReebdexError on
        an error answer. `query` is a dict or a list of pairs (a list value repeats the
        parameter); None values are left out. The building block of every method below."""
        pairs = query.items() if isinstance(query, dict) else (query or [])
        flat = [(k, v) for k, vs in pairs for v in (vs if isinstance(vs, list) else [vs])
                if v is not None]
        url = self.url + path + ("?" + urllib.parse.urlencode(flat) if flat else "")
        request = urllib.request.Request(url, data=body, method=method, headers=headers or {})
        if content_type:
            request.add_header("Content-Type", content_type)
        if self.key is not None:
            request.add_header("Authorization", "Bearer " + self.key)
        try:
            with urllib.request.urlopen(request, timeout=self.timeout) as answer:
                return answer.status, answer.headers, answer.read()
        except urllib.error.HTTPError as answer:
            with answer:
                raise _error_from(answer.code, answer.read()) from None

    def _json(self, method, path, query=None, body=None, content_type=None):
        """A request whose answer is JSON (or empty, for 204): the decoded answer, or None."""
        _, _, data = self.request(method, path, query, body, content_type)
        return json.loads(data) if data else None

    def _send_json(self, method, path, document):
        """A request with a JSON body."""
        return self._json(method, path, body=json.dumps(document).encode(),
                          content_type="application/json")

    def _send_mesh(self, method, path, mesh, query):
        """A request whose body is a mesh's bytes; its file name, if any, goes as `filename`."""
        data, filename = _mesh_bytes(mesh)
        query = dict(query)
        query.setdefault("filename", filename)
        return self._json(method, path, query, data, "application/octet-stream")

    # --- service --------------------------------------------------------------------------

    def health(self):
        """`GET /health`: {"status": "ok"} while the daemon answers (no key needed)."""
        return self._json("GET", "/health")

    def ready(self):
        """`GET /ready`: {"status": "ready", "collections", "models"} once the index is loaded;
        ReebdexError 503 `not_ready` before, or while stopping."""
        return self._json("GET", "/ready")

    def metrics(self):
        """`GET /metrics`: the Prometheus text exposition."""
        return self.request("GET", "/metrics")[2].decode()

    def openapi(self, format="json"):
        """`GET /v1/openapi.json` (a dict) or `/v1/openapi.yaml` (its text): the API's contract
        as the daemon serves it."""
        data = self.request("GET", "/v1/openapi." + format)[2]
        return json.loads(data) if format == "json" else data.decode()

    def save_snapshot(self, path):
        """`POST /v1/snapshot` (admin key): writes a consistent copy of the whole index file
        (SQLite) to `path`, for backups and read replicas; returns its size in bytes."""
        data = self.request("POST", "/v1/snapshot")[2]
        with open(path, "wb") as f:
            f.write(data)
        return len(data)

    # --- collections ----------------------------------------------------------------------

    def collections(self):
        """`GET /v1/collections`: every collection, each {"name", "models", "created_at",
        "settings"}."""
        return self._json("GET", "/v1/collections")["collections"]

    def create_collection(self, name, settings=None):
        """`POST /v1/collections` (admin key): makes an empty collection; omitted settings take
        the daemon's defaults (README, Collection settings). Returns the collection.
        409 `collection_exists`, 400 `invalid_name` or `invalid_setting`."""
        document = {"name": name}
        if settings is not None:
            document["settings"] = settings
        return self._send_json("POST", "/v1/collections", document)

    def collection(self, name):
        """`GET /v1/collections/{name}`: the collection with its settings and chart counts
        ("charts", "disks", "annuli", "damaged_models", "damaged")."""
        return self._json("GET", f"/v1/collections/{_segment(name)}")

    def update_settings(self, name, settings):
        """`PATCH /v1/collections/{name}` (admin key): changes the given settings and reindexes
        every model with them (searches go on meanwhile from the old charts); answers once
        swapped, with the new settings and "reindex" (models, analyses, changed_settings,
        seconds). 422 `reindex_failed` if a model is refused (nothing changed)."""
        return self._send_json("PATCH", f"/v1/collections/{_segment(name)}",
                               {"settings": settings})

    def delete_collection(self, name):
        """`DELETE /v1/collections/{name}` (admin key): the collection and all its models.
        409 `collection_aliased` while an alias points at it."""
        self._json("DELETE", f"/v1/collections/{_segment(name)}")

    # --- models ---------------------------------------------------------------------------

    def _model_path(self, collection, id):
        return f"/v1/collections/{_segment(collection)}/models/{_segment(id)}"

    def models(self, collection, offset=0, limit=100):
        """`GET /v1/collections/{c}/models`: one page, {"results": [summaries], "offset",
        "limit", "total"}, in the index's order; `limit` is 1..1000."""
        return self._json("GET", f"/v1/collections/{_segment(collection)}/models",
                          {"offset": offset, "limit": limit})

    def iter_models(self, collection, page=1000):
        """Every model summary of a collection, page after page."""
        offset = 0
        while True:
            results = self.models(collection, offset, page)["results"]
            yield from results
            if len(results) < page:
                return
            offset += len(results)

    def add_model(self, collection, mesh, id=None, label=None, payload=None, format=None,
                  signatures=False):
        """`POST /v1/collections/{c}/models` (admin key): analyses and stores a new model.

        The id is `id`, else the file name's stem, else the start of the mesh's SHA-256; an id
        already there is 409 `model_exists` (`put_model` replaces). Without `id`, bytes a model
        of the collection has already answer with that model ("existing": True), nothing added.
        `payload` is a JSON object kept with the model and returned with it and with search
        results. Returns the model with its charts (each chart's 64-sample "signature" only with
        `signatures=True`), repairs and timings.
        """
        return self._send_mesh("POST", f"/v1/collections/{_segment(collection)}/models", mesh,
                               {"id": id, "label": label, "payload": _payload_text(payload),
                                "format": format, "signatures": _flag(signatures)})

    def put_model(self, collection, id, mesh, label=None, payload=None, format=None,
                  signatures=False):
        """`PUT /v1/collections/{c}/models/{id}` (admin key): adds the model, or replaces it
        (mesh, label and charts; the stored payload stays unless `payload` is given). Returns
        the model, as `add_model` does."""
        return self._send_mesh("PUT", self._model_path(collection, id), mesh,
                               {"label": label, "payload": _payload_text(payload),
                                "format": format, "signatures": _flag(signatures)})

    def model(self, collection, id, signatures=False):
        """`GET /v1/collections/{c}/models/{id}`: the model's summary, "payload" and the charts
        as stored (or "damaged", why ranking leaves it out): the same fields as a write's
        answer."""
        return self._json("GET", self._model_path(collection, id),
                          {"signatures": _flag(signatures)})

    def set_payload(self, collection, id, payload):
        """`PATCH /v1/collections/{c}/models/{id}` with {"payload": ...} (admin key): replaces
        the model's JSON payload (None removes it), its mesh and charts untouched."""
        return self._send_json("PATCH", self._model_path(collection, id), {"payload": payload})

    def delete_model(self, collection, id):
        """`DELETE /v1/collections/{c}/models/{id}` (admin key)."""
        self._json("DELETE", self._model_path(collection, id))

    def mesh(self, collection, id):
        """`GET .../models/{id}/mesh`: the stored mesh, byte for byte as uploaded."""
        return self.request("GET", self._model_path(collection, id) + "/mesh")[2]

    def thumbnail(self, collection, id):
        """`GET .../models/{id}/thumbnail.png`: the PNG bytes of a 128 x 128 picture of the
        model's charts, made when it was stored (no analysis); 404 `thumbnail_missing` for a
        model stored before thumbnails, until a reindex."""
        return self.request("GET", self._model_path(collection, id) + "/thumbnail.png")[2]

    def charts(self, collection, id):
        """`GET .../models/{id}/charts`: the stored mesh analysed again with its collection's
        settings, as the web page draws it: the analysis of `signatures` plus "id", "label"
        and "geometry" (the chart ids are those of search matches' "model_chart")."""
        return self._json("GET", self._model_path(collection, id) + "/charts")

    # --- search ---------------------------------------------------------------------------

    @staticmethod
    def _ranking_query(k, offset, labels, filters):
        """The query parameters that choose which ranked models come back."""
        pairs = filters.items() if isinstance(filters, dict) else filters
        return {"k": k, "offset": offset or None, "label": _strings(labels) or None,
                "filter": [f"{key}:{_filter_value(v)}" for key, v in pairs] or None}

    def search(self, collection, mesh, k=10, offset=0, labels=(), filters=(), geometry=False,
               format=None):
        """`POST /v1/collections/{c}/search`: ranks the collection against a mesh (nothing
        stored). Returns {"collection" (the one that ranked, an alias resolved), "offset", "results":
        [{"id", "label", "payload", "distance", "rcu", "spectral", "matches"}], "query", "timings_ms"},
        nearest first; `geometry=True` adds the analysed query's "geometry".

        Only sent when given: `offset` skips that many of the ranked
        models (with `k`, pages through them); `labels` keeps models of these labels
        (`label=`, repeated); `filters`, a dict or (key, value) pairs, keeps models whose JSON
        payload has these top-level values (`filter=key:value`, repeated; a value that is not a
        string is sent as its JSON text, True as `true`).
        """
        query = self._ranking_query(k, offset, labels, filters)
        query.update({"geometry": "1" if geometry else None, "format": format})
        return self._send_mesh("POST", f"/v1/collections/{_segment(collection)}/search", mesh,
                               query)

    def similar(self, collection, id, k=10, offset=0, labels=(), filters=()):
        """`GET .../models/{id}/similar`: ranks the collection against a stored model, itself
        left out; the answer of `search` ("query" is the model). `offset`, `labels` and
        `filters` as in `search` (only sent when given)."""
        return self._json("GET", self._model_path(collection, id) + "/similar",
                          self._ranking_query(k, offset, labels, filters))

    def signatures(self, mesh, geometry=False, format=None):
        """`POST /v1/signatures`: the Reeb graph, charts, signatures and spectrum of a mesh
        (nothing stored), with the daemon's default settings."""
        return self._send_mesh("POST", "/v1/signatures", mesh,
                               {"geometry": "1" if geometry else None, "format": format})

    # --- imports and tasks ----------------------------------------------------------------

    def import_meshes(self, collection, meshes, ids=None, labels=None):
        """`POST /v1/collections/{c}/import` (admin key): many meshes in one multipart request,
        stored in the background. Returns the task just started ({"id", "state": "running",
        "total", ...}); follow it with `wait_for_task`.

        `meshes` are paths, or (file name, bytes) pairs; each one's id is its file name's stem
        unless `ids` (one per mesh) says otherwise, and `labels` gives one label per mesh. An id
        already there is replaced. A mesh that fails is counted in the task's "failed" and
        listed in its "failures" with its code; the others go on.
        """
        boundary = "reebdex-" + uuid.uuid4().hex
        parts = [self._file_part(boundary, mesh) for mesh in meshes]
        for name, lines in (("ids", ids), ("labels", labels)):
            if lines is not None:
                parts.append(self._field_part(boundary, name, "\n".join(_strings(lines))))
        body = b"".join(parts) + f"--{boundary}--\r\n".encode()
        return self._json("POST", f"/v1/collections/{_segment(collection)}/import", body=body,
                          content_type=f"multipart/form-data; boundary={boundary}")

    @staticmethod
    def _file_part(boundary, mesh):
        """One `mesh` part of a multipart body."""
        if isinstance(mesh, tuple):
            filename, data = mesh
        else:
            data, filename = _mesh_bytes(mesh)
        quoted = filename.replace("\\", "\\\\").replace('"', "%22")
        head = (f'--{boundary}\r\nContent-Disposition: form-data; name="mesh"; '
                f'filename="{quoted}"\r\nContent-Type: application/octet-stream\r\n\r\n')
        return head.encode() + bytes(data) + b"\r\n"

    @staticmethod
    def _field_part(boundary, name, text):
        """One text field of a multipart body."""
        head = f'--{boundary}\r\nContent-Disposition: form-data; name="{name}"\r\n\r\n'
        return head.encode() + text.encode() + b"\r\n"

    def tasks(self):
        """`GET /v1/tasks`: the daemon's import tasks, newest first (running ones and the last
        100 ended ones; a restart forgets them, never their models)."""
        return self._json("GET", "/v1/tasks")["tasks"]

    def task(self, id):
        """`GET /v1/tasks/{id}`: an import's progress: "state" (running, done, cancelled),
        "total", "done" (committed), "failed", "failures", "seconds", "models_per_second",
        "eta_seconds"."""
        return self._json("GET", f"/v1/tasks/{_segment(id)}")

    def cancel_task(self, id):
        """`DELETE /v1/tasks/{id}` (admin key): takes no further mesh; answers once the meshes
        in flight are stored, with the final report (state "cancelled", or "done" if it had
        ended)."""
        return self._json("DELETE", f"/v1/tasks/{_segment(id)}")

    def wait_for_task(self, task, timeout=3600.0, interval=0.2):
        """Polls a task (its id, or the dict `import_meshes` returned) until it is no longer
        running, and returns its final report; TimeoutError after `timeout` seconds.

        Given the dict, every report read must be of that task (same id, collection and total):
        anything else (a daemon answering for another task) raises ReebdexError with the code
        "task_mismatch" rather than being taken for it. A daemon started again has forgotten
        its tasks: that is 404 `task_not_found`."""
        id = task["id"] if isinstance(task, dict) else task
        deadline = time.monotonic() + timeout
        while True:
            report = self.task(id)
            if isinstance(task, dict):
                _check_same_task(task, report)
            if report["state"] != "running":
                return report
            if time.monotonic() >= deadline:
                raise TimeoutError(f"task {id} still running after {timeout} s")
            time.sleep(interval)

    # --- aliases --------------------------------------------------------------------------

    def aliases(self):
        """`GET /v1/aliases`: every alias, {"name", "collection"}, by name."""
        return self._json("GET", "/v1/aliases")["aliases"]

    def alias(self, name):
        """`GET /v1/aliases/{name}`: {"name", "collection"}; 404 `alias_not_found`."""
        return self._json("GET", f"/v1/aliases/{_segment(name)}")

    def put_alias(self, name, collection):
        """`PUT /v1/aliases/{name}` (admin key): points the alias at a collection, making or
        repointing it in one step (a request through it sees the old collection or the new,
        never a mix). 409 `name_in_use` for a collection's name."""
        return self._send_json("PUT", f"/v1/aliases/{_segment(name)}",
                               {"collection": collection})

    def delete_alias(self, name):
        """`DELETE /v1/aliases/{name}` (admin key); its collection stays."""
        self._json("DELETE", f"/v1/aliases/{_segment(name)}")
