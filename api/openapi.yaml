openapi: 3.0.3
info:
  title: reebdex
  version: 0.1.0
  description: |
    Finds 3D shapes by shape, whatever their pose: Reeb chart unfolding signatures (Tierny,
    Vandeborre, Daoudi 2007) kept in a SQLite index, queries ranked against an in-memory snapshot
    by an optimal chart matching.

    Every route is in the route table (api/route_table.h, api/routes/); tests/api/test_routes.cpp
    checks that this file and that table agree, route for route, method for method and query
    parameter for query parameter.

    An operation takes only the query parameters it lists: any other (a typo such as `?lable=`,
    or `?k=` where the route has none) is refused with 400 `invalid_parameter` naming it and the
    ones the route takes, once the key has been checked and before the body is read (with
    `Expect: 100-continue`, before it is sent). So is a parameter given twice (`?k=1&k=5`).

    Path segments are percent-decoded. Collection names and model ids may hold any printable
    UTF-8 (at most 128 bytes) except '/': an encoded slash (%2F) in a path is refused with
    `invalid_path`.

    Meshes are OFF, OBJ, PLY or STL (ASCII or binary), glTF 2.0 (.gltf with embedded data: URI
    buffers, or .glb; Draco-compressed primitives are refused), 3MF, Collada (.dae) or FBX, sent either as the raw
    body or as the multipart/form-data part named "mesh". Only triangles are read: points and
    lines are left out and reported as the repair "ignored_points_and_lines". A .gltf whose
    buffers are separate files is refused with 422 mesh_buffer_missing, unless they are sent as
    other parts of a multipart upload, each with the uri as its file name. The format is taken from the first of: `?format=`
    (or a multipart field "format"), the file name (the part's, or `?filename=`), the
    Content-Type (model/stl, application/sla, model/obj, application/ply, model/x-off,
    model/gltf-binary, model/gltf+json, model/3mf, model/vnd.collada+xml, ...),
    the bytes themselves.

    Bodies are limited (64 MiB by default, `reebdex serve --max-body`) after chunked decoding and
    after Content-Encoding gzip/deflate/br decompression alike: 413 `body_too_large`. A POST or
    PUT that needs a body and announces none (no Content-Length, not chunked) gets 400
    mesh_missing on a route that takes a mesh and 411 on the others (after the key is checked).
    `Expect: 100-continue` is answered with the final error at once when the key is refused or
    the Content-Length is over the limit.

    Keys (`reebdex serve --admin-key-file/--search-key-file`, or REEBDEX_ADMIN_KEY /
    REEBDEX_SEARCH_KEY) are sent as `Authorization: Bearer KEY`. Read routes need the search key
    or the admin key when a search key is configured (otherwise they are open); write routes need
    the admin key (and are refused when none is configured). No key: 401; a key that is not good
    enough, a search key on a write route included: 403. Without any key configured the daemon
    only listens on loopback, and everything is open.

    Every error, unknown routes (404), wrong methods (405) and internal errors (500) included,
    is `{"error": {"code": "...", "message": "..."}}`.
  license:
    name: see the repository
servers:
  - url: http://127.0.0.1:8080
security:
  - bearer: []
tags:
  - name: service
  - name: collections
  - name: models
  - name: search
  - name: aliases
  - name: web

paths:
  /health:
    get:
      tags: [service]
      summary: liveness
      security: []
      responses:
        "200":
          description: the daemon answers
          content:
            application/json:
              schema:
                type: object
                properties:
                  status: {type: string, enum: [ok]}
  /ready:
    get:
      tags: [service]
      summary: readiness (the index is loaded and the daemon is not stopping)
      security: []
      responses:
        "200":
          description: ready
          content:
            application/json:
              schema:
                type: object
                properties:
                  status: {type: string, enum: [ready]}
                  collections: {type: integer}
                  models: {type: integer}
        "503": {$ref: "#/components/responses/Error"}
  /metrics:
    get:
      tags: [service]
      summary: Prometheus metrics
      description: |
        reebdex_requests_total{route,status}, reebdex_request_duration_seconds{route}
        (histogram), reebdex_errors_total{code}, reebdex_signature_seconds (histogram),
        reebdex_models{collection}, reebdex_charts{collection}, reebdex_collections,
        reebdex_ready. `route` is the route's path template, or "unmatched".
      responses:
        "200":
          description: text exposition format 0.0.4
          content:
            text/plain:
              schema: {type: string}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}

  /v1/openapi.yaml:
    get:
      tags: [service]
      summary: this contract, as YAML (no key needed)
      security: []
      responses:
        "200":
          description: api/openapi.yaml, as built into the daemon
          content:
            application/yaml:
              schema: {type: string}
  /v1/openapi.json:
    get:
      tags: [service]
      summary: this contract, as JSON (no key needed)
      security: []
      responses:
        "200":
          description: the same document as JSON
          content:
            application/json:
              schema: {type: object}

  /v1/collections:
    get:
      tags: [collections]
      summary: list collections
      responses:
        "200":
          description: every collection
          content:
            application/json:
              schema:
                type: object
                properties:
                  collections:
                    type: array
                    items: {$ref: "#/components/schemas/Collection"}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
    post:
      tags: [collections]
      summary: create a collection (admin key)
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              required: [name]
              properties:
                name: {type: string, description: "printable UTF-8 without '/', at most 128 bytes"}
                settings: {$ref: "#/components/schemas/Settings"}
      responses:
        "201":
          description: created; Location gives its path
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Collection"}
        "400": {$ref: "#/components/responses/Error"}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "409": {$ref: "#/components/responses/Error"}
        "411": {$ref: "#/components/responses/Error"}
        "413": {$ref: "#/components/responses/Error"}

  /v1/collections/{collection}:
    parameters:
      - $ref: "#/components/parameters/collection"
    get:
      tags: [collections]
      summary: a collection's statistics
      responses:
        "200":
          description: the collection, with its chart counts
          content:
            application/json:
              schema:
                allOf:
                  - $ref: "#/components/schemas/Collection"
                  - type: object
                    properties:
                      charts: {type: integer}
                      disks: {type: integer}
                      annuli: {type: integer}
                      damaged_models:
                        type: integer
                        description: stored models left out of ranking because their rows are damaged (docs/storage.md, Damage)
                      damaged:
                        type: array
                        description: the first 100 of them by id, with the reason
                        items:
                          type: object
                          properties:
                            id: {type: string}
                            reason: {type: string}
                      ranking:
                        type: string
                        enum: [rcu, spectral, rigid, fused, auto]
                        description: the collection's `ranking` setting
                      term_weights: {$ref: "#/components/schemas/TermWeights"}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
    patch:
      tags: [collections]
      summary: change a collection's settings (admin key)
      description: |
        Every stored mesh is analysed again with the settings changed as given, while searches
        are answered from the old charts; then all charts, the settings and their generation are
        swapped in one transaction. Answers once the swap is done. 400 invalid_setting (unknown
        setting, bad value), 409 reindex_running, 422 reindex_failed (a model the new settings
        refuse, or whose stored mesh is damaged, named with model_damaged: nothing changed),
        503 reindex_contended.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              required: [settings]
              properties:
                settings: {$ref: "#/components/schemas/Settings"}
      responses:
        "200":
          description: the collection with its new settings, and what the reindex did
          content:
            application/json:
              schema:
                allOf:
                  - $ref: "#/components/schemas/Collection"
                  - type: object
                    properties:
                      reindex:
                        type: object
                        properties:
                          models: {type: integer}
                          analyses: {type: integer}
                          changed_settings: {type: array, items: {type: string}}
                          seconds: {type: number}
        "400": {$ref: "#/components/responses/Error"}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
        "409": {$ref: "#/components/responses/Error"}
        "422": {$ref: "#/components/responses/Error"}
        "503": {$ref: "#/components/responses/Error"}
    delete:
      tags: [collections]
      summary: delete a collection and all its models (admin key)
      responses:
        "204": {description: deleted}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}

  /v1/collections/{collection}/models:
    parameters:
      - $ref: "#/components/parameters/collection"
    get:
      tags: [models]
      summary: list models, paged (in the index's order)
      parameters:
        - {name: offset, in: query, schema: {type: integer, minimum: 0, default: 0}}
        - {name: limit, in: query, schema: {type: integer, minimum: 1, maximum: 1000, default: 100}}
      responses:
        "200":
          description: one page
          content:
            application/json:
              schema:
                type: object
                properties:
                  results:
                    type: array
                    items: {$ref: "#/components/schemas/ModelSummary"}
                  offset: {type: integer}
                  limit: {type: integer}
                  total: {type: integer}
        "400": {$ref: "#/components/responses/Error"}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
    post:
      tags: [models]
      summary: add a mesh (admin key)
      description: |
        The id is `?id=` (or the multipart field "id"), else the file name without its extension,
        else the first 16 hex digits of the mesh's SHA-256. An existing id is a 409 (use PUT to
        replace).
      parameters:
        - {name: id, in: query, schema: {type: string}}
        - {name: label, in: query, schema: {type: string}}
        - $ref: "#/components/parameters/payload"
        - $ref: "#/components/parameters/signatures"
        - $ref: "#/components/parameters/format"
        - $ref: "#/components/parameters/filename"
      requestBody: {$ref: "#/components/requestBodies/Mesh"}
      responses:
        "200":
          description: |
            no id was given (?id= or the field "id") and a model of the collection has these
            bytes already: that model ("existing": true), nothing added. A label or payload other
            than that model's is 409 model_exists instead (answering would drop them).
          content:
            application/json:
              schema: {$ref: "#/components/schemas/StoredModel"}
        "201":
          description: stored; Location gives its path
          content:
            application/json:
              schema: {$ref: "#/components/schemas/StoredModel"}
        "400": {$ref: "#/components/responses/Error"}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
        "409": {$ref: "#/components/responses/Error"}
        "411": {$ref: "#/components/responses/Error"}
        "413": {$ref: "#/components/responses/Error"}
        "415": {$ref: "#/components/responses/Error"}
        "422": {$ref: "#/components/responses/Error"}
        "503": {$ref: "#/components/responses/Error"}

  /v1/collections/{collection}/models/{id}:
    parameters:
      - $ref: "#/components/parameters/collection"
      - $ref: "#/components/parameters/id"
    get:
      tags: [models]
      summary: a model's summary and the charts ranking uses
      description: |
        The charts as stored (their samples as analysed, with ?signatures=1). A model whose rows
        are damaged, and so left out of ranking, has `damaged` (why) instead of `charts`. A write's
        answer and this one agree field for field.
      parameters:
        - $ref: "#/components/parameters/signatures"
      responses:
        "200":
          description: the model
          content:
            application/json:
              schema:
                allOf:
                  - $ref: "#/components/schemas/ModelSummary"
                  - type: object
                    properties:
                      charts:
                        type: array
                        items: {$ref: "#/components/schemas/Chart"}
                      damaged: {type: string, description: why ranking leaves it out}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
    put:
      tags: [models]
      summary: add or replace a mesh (admin key)
      parameters:
        - {name: label, in: query, schema: {type: string}}
        - $ref: "#/components/parameters/payload"
        - $ref: "#/components/parameters/signatures"
        - $ref: "#/components/parameters/format"
        - $ref: "#/components/parameters/filename"
      requestBody: {$ref: "#/components/requestBodies/Mesh"}
      responses:
        "200":
          description: replaced
          content:
            application/json:
              schema: {$ref: "#/components/schemas/StoredModel"}
        "201":
          description: created
          content:
            application/json:
              schema: {$ref: "#/components/schemas/StoredModel"}
        "400": {$ref: "#/components/responses/Error"}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
        "411": {$ref: "#/components/responses/Error"}
        "413": {$ref: "#/components/responses/Error"}
        "415": {$ref: "#/components/responses/Error"}
        "422": {$ref: "#/components/responses/Error"}
        "503": {$ref: "#/components/responses/Error"}
    patch:
      tags: [models]
      summary: change a model's payload (admin key)
      description: Nothing is analysed; the model's charts stay as they are.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              required: [payload]
              properties:
                payload: {type: object, nullable: true, description: "the new payload; null removes it"}
      responses:
        "200":
          description: the model with its new payload
          content:
            application/json:
              schema: {$ref: "#/components/schemas/ModelSummary"}
        "400": {$ref: "#/components/responses/Error"}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
        "411": {$ref: "#/components/responses/Error"}
    delete:
      tags: [models]
      summary: delete a model (admin key)
      responses:
        "204": {description: deleted}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}

  /v1/collections/{collection}/models/{id}/mesh:
    parameters:
      - $ref: "#/components/parameters/collection"
      - $ref: "#/components/parameters/id"
    get:
      tags: [models]
      summary: the stored mesh, byte for byte as uploaded
      description: |
        The bytes are checked against the model's content hash (SHA-256 of the upload) before
        they are sent: a stored mesh that does not match, or does not decompress, is 500
        model_damaged naming the model (docs/storage.md, Stored meshes); a PUT of the mesh mends it.
      responses:
        "200":
          description: the mesh file; X-Mesh-Format says off, obj, ply, stl, gltf, glb, 3mf, dae or fbx
          content:
            application/octet-stream:
              schema: {type: string, format: binary}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}

  /v1/collections/{collection}/models/{id}/similar:
    parameters:
      - $ref: "#/components/parameters/collection"
      - $ref: "#/components/parameters/id"
    get:
      tags: [search]
      summary: rank the collection against a stored model (itself left out)
      parameters:
        - $ref: "#/components/parameters/k"
        - $ref: "#/components/parameters/offset"
        - $ref: "#/components/parameters/label_filter"
        - $ref: "#/components/parameters/payload_filter"
        - $ref: "#/components/parameters/mode"
      responses:
        "200":
          description: the k nearest models
          content:
            application/json:
              schema:
                type: object
                properties:
                  collection: {type: string, description: the collection ranked (an alias's target)}
                  mode: {type: string, enum: [global, partial], description: the mode ranked by}
                  offset: {type: integer}
                  results:
                    type: array
                    items: {$ref: "#/components/schemas/RankedModel"}
                  weights:
                    allOf: [{$ref: "#/components/schemas/TermWeights"}]
                    nullable: true
                    description: what it ranked with; null in partial mode (the charts alone)
                  query:
                    type: object
                    properties:
                      id: {type: string}
                      label: {type: string}
                      charts: {type: integer}
                      disks: {type: integer}
                      annuli: {type: integer}
                  ranking_threads:
                    type: integer
                    description: its ranking's share of --ranking-threads (docs/api.md, Searches at once)
                  timings_ms:
                    type: object
                    properties:
                      ranking: {type: number}
                      total: {type: number}
        "400": {$ref: "#/components/responses/Error"}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
        "503": {$ref: "#/components/responses/Error"}

  /v1/collections/{collection}/models/{id}/charts:
    parameters:
      - $ref: "#/components/parameters/collection"
      - $ref: "#/components/parameters/id"
    get:
      tags: [models]
      summary: a stored model analysed again, as the web page draws it
      description: |
        The stored mesh is read back and analysed with its collection's settings (one analysis,
        like a search's), so its charts are those the index holds and their ids those of search
        matches' "model_chart": the analysis of POST /v1/signatures, plus "id", "label" and
        "geometry" (the cleaned mesh the charts refer to, which is not the uploaded one:
        cleaning merges, drops and reorders).
      responses:
        "200":
          description: the analysis with its geometry
          content:
            application/json:
              schema:
                allOf:
                  - {$ref: "#/components/schemas/Analysis"}
                  - type: object
                    properties:
                      id: {type: string}
                      label: {type: string}
                      geometry: {$ref: "#/components/schemas/Geometry"}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
        "422": {$ref: "#/components/responses/Error"}
        "500": {$ref: "#/components/responses/Error"}
        "503": {$ref: "#/components/responses/Error"}

  /v1/collections/{collection}/models/{id}/thumbnail.png:
    parameters:
      - $ref: "#/components/parameters/collection"
      - $ref: "#/components/parameters/id"
    get:
      tags: [models]
      summary: the model's thumbnail, made when it was stored
      description: |
        A 128 x 128 PNG of the model's Reeb charts (each in its colour, transparent around the
        shape), made from the analysis when the model is stored or reindexed and stored with it:
        showing it costs no analysis. Models stored before thumbnails existed answer 404
        thumbnail_missing until a reindex.
      responses:
        "200":
          description: the picture
          content:
            image/png:
              schema: {type: string, format: binary}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
        "500": {$ref: "#/components/responses/Error"}

  /v1/collections/{collection}/search:
    parameters:
      - $ref: "#/components/parameters/collection"
    post:
      tags: [search]
      summary: rank the collection against an uploaded mesh (nothing stored)
      description: |
        `offset` and `k` page through the ranking; `label` and `filter` narrow the models ranked
        before the top k is taken, so a filtered answer is exact: the k nearest of the models
        admitted. A request without a body (no Content-Length, not chunked) is 400 mesh_missing.
        Searches (and similars) take a place among --max-searches; past --max-queued-searches
        waiting for one, 503 overloaded with Retry-After: 1 (docs/api.md, Searches at once).
      parameters:
        - $ref: "#/components/parameters/k"
        - $ref: "#/components/parameters/offset"
        - $ref: "#/components/parameters/label_filter"
        - $ref: "#/components/parameters/payload_filter"
        - $ref: "#/components/parameters/mode"
        - $ref: "#/components/parameters/format"
        - $ref: "#/components/parameters/filename"
        - $ref: "#/components/parameters/geometry"
      requestBody: {$ref: "#/components/requestBodies/Mesh"}
      responses:
        "200":
          description: the k nearest models
          content:
            application/json:
              schema:
                type: object
                properties:
                  collection: {type: string, description: the collection ranked (an alias's target)}
                  mode: {type: string, enum: [global, partial], description: the mode ranked by}
                  offset: {type: integer}
                  results:
                    type: array
                    items: {$ref: "#/components/schemas/RankedModel"}
                  weights:
                    allOf: [{$ref: "#/components/schemas/TermWeights"}]
                    nullable: true
                    description: what it ranked with; null in partial mode (the charts alone)
                  query:
                    type: object
                    properties:
                      vertices: {type: integer}
                      faces: {type: integer}
                      genus: {type: integer}
                      surface_area: {type: number}
                      charts: {type: integer}
                      disks: {type: integer}
                      annuli: {type: integer}
                      format: {type: string}
                      repairs:
                        type: array
                        items: {$ref: "#/components/schemas/Repair"}
                      geometry: {$ref: "#/components/schemas/Geometry"}
                  ranking_threads:
                    type: integer
                    description: its ranking's share of --ranking-threads (docs/api.md, Searches at once)
                  timings_ms:
                    type: object
                    properties:
                      analysis: {type: number}
                      ranking: {type: number}
                      total: {type: number}
        "400": {$ref: "#/components/responses/Error"}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
        "411": {$ref: "#/components/responses/Error"}
        "413": {$ref: "#/components/responses/Error"}
        "415": {$ref: "#/components/responses/Error"}
        "422": {$ref: "#/components/responses/Error"}
        "503": {$ref: "#/components/responses/Error"}

  /v1/signatures:
    post:
      tags: [search]
      summary: the Reeb graph, charts and signatures of a mesh (nothing stored)
      description: |
        The same object as `reebdex signature --json` prints, plus "format", and "geometry" with
        `?geometry=1`.
      parameters:
        - $ref: "#/components/parameters/format"
        - $ref: "#/components/parameters/filename"
        - $ref: "#/components/parameters/geometry"
      requestBody: {$ref: "#/components/requestBodies/Mesh"}
      responses:
        "200":
          description: the analysis
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Analysis"}
        "400": {$ref: "#/components/responses/Error"}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "411": {$ref: "#/components/responses/Error"}
        "413": {$ref: "#/components/responses/Error"}
        "415": {$ref: "#/components/responses/Error"}
        "422": {$ref: "#/components/responses/Error"}
        "503": {$ref: "#/components/responses/Error"}

  /v1/snapshot:
    post:
      tags: [service]
      summary: a consistent copy of the whole index file, for backups and read replicas (admin key)
      description: |
        Written with VACUUM INTO next to the database, streamed back, and removed. No body.
      responses:
        "200":
          description: the SQLite database
          content:
            application/vnd.sqlite3:
              schema: {type: string, format: binary}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "500": {$ref: "#/components/responses/Error"}

  /v1/collections/{collection}/import:
    parameters:
      - $ref: "#/components/parameters/collection"
    post:
      tags: [models]
      summary: import many meshes in one request (admin key); answered 202 with a task
      description: |
        multipart/form-data: one part named `mesh` per mesh (its file name gives its id, its
        stem, and its format, by extension or the part's Content-Type), and optional fields
        `ids` and `labels` of one line per mesh, in order. Up to 10,000 meshes within the body
        limit (--max-body). The meshes are analysed with the collection's settings and stored in
        the background, as many at once as there are analysis slots, each in its own
        transaction: a model counted `done` is committed. An id already there is replaced.
        A part without a file name gets the start of its content hash as its id. Through an alias,
        the whole import goes to the collection it points at when the import begins. 503
        imports_busy while four imports run. 400 invalid_id (two meshes of one id), invalid_parameter
        (`ids` or `labels` not one line per mesh), mesh_missing; 415 unsupported_media_type
        (not multipart). A mesh that fails is counted in the task with its code.
      requestBody:
        required: true
        content:
          multipart/form-data:
            schema:
              type: object
              properties:
                mesh: {type: array, items: {type: string, format: binary}}
                ids: {type: string, description: one id per line}
                labels: {type: string, description: one label per line}
      responses:
        "202":
          description: the task, just started (Location is /v1/tasks/{task})
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Task"}
        "400": {$ref: "#/components/responses/Error"}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
        "413": {$ref: "#/components/responses/Error"}
        "415": {$ref: "#/components/responses/Error"}

  /v1/tasks:
    get:
      tags: [models]
      summary: the daemon's import tasks, newest first (the last 100 ended ones are kept)
      responses:
        "200":
          description: the tasks
          content:
            application/json:
              schema:
                type: object
                properties:
                  tasks: {type: array, items: {$ref: "#/components/schemas/Task"}}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}

  /v1/tasks/{task}:
    parameters:
      - name: task
        in: path
        required: true
        schema: {type: string}
    get:
      tags: [models]
      summary: an import's progress
      responses:
        "200":
          description: the task
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Task"}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
    delete:
      tags: [models]
      summary: cancel an import (admin key)
      description: |
        No further mesh is taken; those being analysed or written finish and count. Answers once
        the task has stopped, with its final report (state `cancelled`, or `done` if it ended
        first). Tasks live in the daemon's memory: a restart forgets them, never their models.
      responses:
        "200":
          description: the task as it ended
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Task"}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}

  /v1/aliases:
    get:
      tags: [aliases]
      summary: list aliases
      responses:
        "200":
          description: every alias, by name
          content:
            application/json:
              schema:
                type: object
                properties:
                  aliases: {type: array, items: {$ref: "#/components/schemas/Alias"}}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}

  /v1/aliases/{alias}:
    parameters:
      - name: alias
        in: path
        required: true
        schema: {type: string}
    get:
      tags: [aliases]
      summary: the collection an alias points at
      responses:
        "200":
          description: the alias
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Alias"}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
    put:
      tags: [aliases]
      summary: point an alias at a collection, or repoint it (admin key)
      description: |
        Atomic for readers: a request through the alias acts wholly on the old collection or
        wholly on the new one. Every collection route takes an alias in place of the collection's
        name (reads, searches, model writes), except creating, changing and deleting a collection.
        Aliases and collections share one namespace (409 name_in_use); a collection an alias
        points at cannot be deleted (409 collection_aliased); an alias points at a collection, not
        at another alias (404 collection_not_found).
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              required: [collection]
              properties:
                collection: {type: string}
      responses:
        "200":
          description: repointed
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Alias"}
        "201":
          description: made
          content:
            application/json:
              schema: {$ref: "#/components/schemas/Alias"}
        "400": {$ref: "#/components/responses/Error"}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
        "409": {$ref: "#/components/responses/Error"}
    delete:
      tags: [aliases]
      summary: delete an alias (admin key); its collection stays
      responses:
        "204": {description: deleted}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}

  /:
    get:
      tags: [web]
      summary: the web page (search by shape, match view, a model's charts)
      security: []
      description: |
        index.html from `reebdex serve --web-root` (default: web/ beside the executable, built
        by scripts/build from the repository's web/ folder). Its scripts come from /web/{file};
        nothing is loaded from elsewhere. Without a built page: 404 `web_page_not_built`.
      responses:
        "200":
          description: the page
          content:
            text/html:
              schema: {type: string}
        "404": {$ref: "#/components/responses/Error"}
  /web/{file}:
    parameters:
      - name: file
        in: path
        required: true
        schema: {type: string}
    get:
      tags: [web]
      summary: one file of the web page (app.js, style.css, ...)
      security: []
      responses:
        "200":
          description: the file, with the Content-Type of its extension
          content:
            text/javascript:
              schema: {type: string}
            text/css:
              schema: {type: string}
        "404": {$ref: "#/components/responses/Error"}

components:
  securitySchemes:
    bearer:
      type: http
      scheme: bearer
  parameters:
    collection:
      name: collection
      in: path
      required: true
      schema: {type: string}
    id:
      name: id
      in: path
      required: true
      schema: {type: string}
    k:
      name: k
      in: query
      schema: {type: integer, minimum: 1, maximum: 1000, default: 10}
    offset:
      name: offset
      in: query
      description: ranked answers skipped before the k returned (a search's next page)
      schema: {type: integer, minimum: 0, maximum: 10000, default: 0}
    mode:
      name: mode
      in: query
      description: |
        global (the default) compares whole shapes with the collection's distance; partial ranks
        by how well each model contains the query, a part of a shape (a hand, a head): each query
        chart matched with a model chart of its type, the matched model charts touching as the
        query's do (a connected piece of the model's Reeb graph), the rest of the model free. An
        uploaded query is then analysed as a part: every hole (its cut) is capped, never refused
        as mesh_open, and the charts over the cap are left out. Results' `matches` name the
        model charts the part matched: where in the model it sits.
      schema: {type: string, enum: [global, partial], default: global}
    label_filter:
      name: label
      in: query
      description: only models with one of these labels are ranked (repeatable)
      schema: {type: array, items: {type: string}}
      style: form
      explode: true
    payload_filter:
      name: filter
      in: query
      description: |
        key:value (split at the first ':'): only models whose payload's top-level member `key`
        holds `value` are ranked: a string equal to it, or a number, true, false or null written
        so in JSON (filter=price:4 matches 4 and "4"). Objects and arrays match nothing.
        Repeatable: every filter must hold.
      schema: {type: array, items: {type: string}}
      style: form
      explode: true
    signatures:
      name: signatures
      in: query
      description: 1 or true adds each chart's "signature" (its 64 samples, most of the answer)
      schema: {type: string, enum: ["0", "1", "false", "true"]}
    payload:
      name: payload
      in: query
      description: |
        the model's payload, a JSON object of at most 16384 bytes (compact), or the multipart field
        "payload"; 400 invalid_payload otherwise. Without it a replaced model keeps its payload.
      schema: {type: string}
    format:
      name: format
      in: query
      schema: {type: string, enum: [off, obj, ply, stl, gltf, glb, 3mf, dae, fbx]}
    filename:
      name: filename
      in: query
      description: a file name whose extension gives the format
      schema: {type: string}
    geometry:
      name: geometry
      in: query
      description: |
        1 or true adds "geometry", the analysed mesh with each triangle's chart; refused with
        422 geometry_too_large for a mesh of more than 1,000,000 triangles
      schema: {type: string, enum: ["0", "1", "true", "false"]}
  requestBodies:
    Mesh:
      required: true
      content:
        application/octet-stream:
          schema: {type: string, format: binary}
        multipart/form-data:
          schema:
            type: object
            required: [mesh]
            properties:
              mesh: {type: string, format: binary}
              id: {type: string}
              label: {type: string}
              format: {type: string}
  responses:
    Error:
      description: |
        An error. Codes and statuses (api/error_status.cpp): 400 bad_request, invalid_json,
        invalid_parameter, invalid_name, invalid_id, invalid_path, invalid_setting, invalid_payload, mesh_missing, mesh_empty,
        mesh_parse_error, mesh_truncated, mesh_coordinates_not_finite, mesh_index_out_of_range,
        mesh_reader_crashed (the contained reader of glTF/3MF/Collada/FBX crashed on the file);
        401 unauthorized; 403 forbidden, host_not_allowed, origin_not_allowed, read_only (a write
        to an index served read-only: its file or mount cannot be written); 404 not_found,
        collection_not_found, model_not_found, alias_not_found, task_not_found, thumbnail_missing; 405 method_not_allowed; 408 request_timeout;
        409 collection_exists, model_exists, name_in_use (an alias and a collection of one name),
        collection_aliased (deleting a collection an alias points at), settings_changed,
        collection_replaced (a write, reindex or import prepared against a collection since deleted
        and made again under its name), reindex_running; 411 length_required; 413 body_too_large;
        414 uri_too_long; 415 mesh_format_unknown, unsupported_media_type;
        431 headers_too_large;
        422 mesh_too_many_vertices, mesh_too_many_faces, mesh_not_manifold, mesh_not_orientable,
        mesh_open, mesh_no_area, mesh_no_faces (only points and lines), mesh_buffer_missing (a .gltf
        buffer that is a separate file), mesh_external_reference (a glTF image or extension uri, or
        a Collada url, naming another file or address), mesh_expansion_limit (instancing, zeros or
        embedding past what the file's size allows), mesh_reader_limit (the reader's memory or time
        limit),
        mesh_too_coarse, part_too_complex (mode=partial with a query of more than 64 Reeb charts),
        spectrum_failed (the Laplace-Beltrami spectrum could not be computed),
        rigid_descriptor_failed (the panoramic views could not be made: no area or pose),
        reeb_graph_inconsistent, reeb_loops_mismatch,
        reeb_chart_topology, reindex_failed, geometry_too_large (?geometry=1 on a mesh of more than 1,000,000
        triangles); 500 internal_error, reader_missing (the reader of the asset formats, reebdex-reader,
        is not installed beside the daemon), io_error, storage_error, storage_corrupt, model_damaged;
        501 transfer_encoding_unsupported; 503 out_of_memory, not_ready, storage_busy, imports_busy (four imports running), reindex_contended,
        unauthenticated_busy (the workers that requests without a key may hold are all taken),
        workers_busy (every worker is busy and as many requests wait for one as may),
        overloaded (as many searches wait for a place as --max-queued-searches lets),
        analysis_timeout (the analysis ran longer than --max-analysis-seconds); every 503 has
        Retry-After: 1;
        505 http_version_not_supported; 507 storage_full. (An analysis whose client has gone
        ends with analysis_cancelled, 499, which no client receives.) Range and If-Range are
        ignored: every answer is the whole body.
      content:
        application/json:
          schema: {$ref: "#/components/schemas/Error"}
  schemas:
    Error:
      type: object
      required: [error]
      properties:
        error:
          type: object
          required: [code, message]
          properties:
            code: {type: string, example: mesh_not_manifold}
            message: {type: string}
    Task:
      type: object
      properties:
        id:
          type: string
          description: import- and 16 random hex digits, never an earlier daemon's task's
          example: import-3f9c2a17d04be865
        collection: {type: string}
        state: {type: string, enum: [running, done, cancelled]}
        total: {type: integer}
        done: {type: integer, description: models stored (committed)}
        failed: {type: integer}
        failures:
          type: array
          items:
            type: object
            properties:
              id: {type: string}
              code: {type: string}
              message: {type: string}
        seconds: {type: number}
        models_per_second: {type: number}
        eta_seconds: {type: number, nullable: true, description: while running}
    Alias:
      type: object
      properties:
        name: {type: string}
        collection: {type: string, description: the collection it points at}
    Collection:
      type: object
      properties:
        name: {type: string}
        models: {type: integer}
        created_at: {type: string, format: date-time}
        settings: {$ref: "#/components/schemas/Settings"}
    Settings:
      type: object
      description: |
        What a collection's charts and distances are made with (docs/storage.md, Collection
        settings). In a request, omitted settings keep their value (the daemon's default at
        creation); an unknown setting or a bad value is 400 invalid_setting naming it.
        signature_version is reebdex's own (it may be given only with the current value).
      additionalProperties: false
      properties:
        persistence: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.07}
        feature_radius: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.1}
        span_floor: {type: number, minimum: 0, maximum: 1, default: 0.02}
        max_vertices: {type: integer, minimum: 4, default: 2000000}
        max_faces: {type: integer, minimum: 4, default: 8000000}
        min_vertices: {type: integer, minimum: 0, default: 500}
        simplify_above: {type: integer, minimum: 1000, default: 100000}
        max_hole_area: {type: number, minimum: 0, maximum: 1, default: 0.3}
        repair: {type: string, enum: [strict, auto, wrap], default: auto}
        wrap_resolution: {type: integer, minimum: 16, maximum: 1024, default: 64}
        eigenvalues: {type: integer, minimum: 0, maximum: 200, default: 20}
        spectrum_vertices: {type: integer, minimum: 500, maximum: 100000, default: 10000}
        chart_metric: {type: string, enum: [l1, log, attributes], default: log}
        unmatched: {type: string, enum: [free, constant, neutral], default: constant}
        unmatched_price: {type: number, minimum: 0, default: 1}
        area_weight: {type: boolean, default: true}
        attribute_weight: {type: number, minimum: 0, default: 0}
        normalise: {type: boolean, default: false}
        split_disks: {type: boolean, default: false}
        ranking:
          type: string
          enum: [rcu, spectral, rigid, fused, auto]
          default: auto
          description: |
            rcu (Reeb charts), spectral (Laplace-Beltrami spectrum), rigid (panoramic views),
            fused (the three, with rigid_weight as set) or auto (fused, rigid_weight chosen from
            the collection's own term agreement: TermWeights)
        spectral_weight: {type: number, minimum: 0, maximum: 1, default: 0.95}
        rigid_weight:
          type: number
          minimum: 0
          maximum: 1
          default: 0
          description: r of the fused distance under ranking fused (unused under auto)
        spectral_distance: {type: string, enum: [log, log_l1, weyl], default: log}
        signature_version: {type: integer}
    ModelSummary:
      type: object
      properties:
        id: {type: string}
        label: {type: string}
        vertices: {type: integer}
        faces: {type: integer}
        genus: {type: integer}
        chart_count: {type: integer}
        surface_area: {type: number}
        content_hash: {type: string, description: hex SHA-256 of the uploaded bytes}
        signature_version: {type: integer}
        created_at: {type: string, format: date-time}
        payload: {type: object, description: "the model's payload; {} when it has none"}
    StoredModel:
      allOf:
        - $ref: "#/components/schemas/ModelSummary"
        - type: object
          properties:
            format: {type: string}
            existing:
              type: boolean
              description: |
                true when a POST without an id sent bytes a model of the collection has already:
                that model is the answer (200) and nothing is added; no repairs or timings then
            repairs:
              type: array
              items: {$ref: "#/components/schemas/Repair"}
            charts:
              type: array
              description: as the index stores them, equal field for field to a GET's
              items: {$ref: "#/components/schemas/Chart"}
            timings_ms: {type: object, additionalProperties: {type: number}}
    Repair:
      type: object
      properties:
        kind: {type: string}
        count: {type: integer}
        message: {type: string}
    Chart:
      type: object
      properties:
        id: {type: integer}
        type: {type: string, enum: [disk, annulus]}
        arc: {type: integer}
        nodes:
          type: array
          nullable: true
          items: {type: integer}
          description: |
            the Reeb graph nodes the chart's arc runs between (charts sharing one touch, which
            partial search reads); null for a model stored before schema 7, until a reindex
        area_ratio: {type: number}
        f_span_ratio: {type: number}
        boundary_perimeters: {type: array, items: {type: number}}
        face_count: {type: integer}
        euler_characteristic: {type: integer}
        signature: {type: array, items: {type: number}, minItems: 64, maxItems: 64}
    RankedModel:
      type: object
      properties:
        id: {type: string}
        label: {type: string}
        payload: {type: object, description: "the model's payload; {} when it has none"}
        distance:
          type: number
          description: as the collection's `ranking` setting ranks (fused by default)
        rcu:
          type: number
          description: the Reeb charts' matching distance (a part of `distance`)
        spectral:
          type: number
          nullable: true
          description: |
            the distance between the log Laplace-Beltrami spectra (a part); null for a model of a
            collection made without spectra (`eigenvalues` 0)
        rigid:
          type: number
          nullable: true
          description: |
            the distance between the panoramic views (the rigid part); null for a model stored
            before the rigid term (schema 9), until a reindex
        matches:
          type: array
          description: |
            the chart pairs matched (query chart id, model chart id, the pair's cost); in partial
            mode the model charts are the region of the model that contains the query
          items:
            type: object
            properties:
              query_chart: {type: integer}
              model_chart: {type: integer}
              distance: {type: number}
    TermWeights:
      type: object
      description: |
        The weights a collection ranks with (docs/api.md, Ranking terms and weights): its settings' own, or
        under ranking auto the rigid weight chosen from its term agreement, measured on a sample
        of at most 256 of its models and kept until its model count moves by 10 % or a reindex.
      properties:
        rigid_weight: {type: number}
        spectral_weight: {type: number}
        agreement:
          type: object
          nullable: true
          description: under ranking auto, the agreement measured; null otherwise
          properties:
            intrinsic: {type: number, description: "charts and spectrum: shared share of 5 nearest"}
            extrinsic: {type: number, description: "panoramic views and D2: the same"}
            models: {type: integer, description: the sampled models that have every term}
            minimum:
              type: integer
              description: |
                the fewest models measured (20); with fewer the agreement is not measured (0 and
                0) and counts as even: rigid_weight 0.45
        measured_at_models:
          type: integer
          nullable: true
          description: the collection's model count when the agreement was measured
    Geometry:
      type: object
      description: |
        The analysed mesh (cleaned, maybe refined) that the chart ids refer to, for drawing.
        Triangle t is (triangles[3t], triangles[3t+1], triangles[3t+2]), vertex v at
        positions[3v..3v+2]; face_charts[t] is the chart holding the triangle's mean f (a
        triangle crossed by a chart boundary is split there in the analysis, not here).
      properties:
        positions: {type: array, items: {type: number}}
        triangles: {type: array, items: {type: integer}}
        face_charts: {type: array, items: {type: integer}}
        chart_types: {type: array, items: {type: string, enum: [disk, annulus]}}
    Analysis:
      type: object
      properties:
        signature_version: {type: integer}
        vertices: {type: integer}
        faces: {type: integer}
        genus: {type: integer}
        surface_area: {type: number}
        geodesic_diameter: {type: number}
        format: {type: string}
        repairs:
          type: array
          items: {$ref: "#/components/schemas/Repair"}
        feature_points: {type: array, items: {type: object}}
        critical_points_before_simplification: {type: integer}
        reeb_graph: {type: object}
        charts:
          type: array
          items: {$ref: "#/components/schemas/Chart"}
        spectrum:
          type: array
          items: {type: number}
          description: |
            the smallest non-zero Laplace-Beltrami eigenvalues of the analysed mesh scaled to unit
            area, ascending (as many as the collection's eigenvalues setting; none for 0)
        rigid:
          type: object
          nullable: true
          description: the rigid terms, raw like the spectrum (what the index stores)
          properties:
            version: {type: integer, description: the descriptor's version}
            size: {type: integer, description: the panorama's values (486)}
            panorama: {type: array, items: {type: number}}
            d2: {type: array, items: {type: number}, minItems: 64, maxItems: 64}
        timings_ms:
          type: object
          description: the stages' milliseconds; `rigid` is the panoramic views and D2
          additionalProperties: {type: number}
