# docker compose -f docker/compose.yaml up -d   (from the repository root)
services:
  reebdex:
    image: reebdex  # built here when missing; or by docker build -t reebdex (README, Docker)
    build:
      context: ..
      dockerfile: docker/Dockerfile
    ports:
      - "127.0.0.1:8080:8080"
    environment:
      REEBDEX_ADMIN_KEY: ${REEBDEX_ADMIN_KEY:?set an admin key}
      REEBDEX_SEARCH_KEY: ${REEBDEX_SEARCH_KEY:?set a search key}
    volumes:
      - reebdex-index:/var/lib/reebdex
    restart: unless-stopped
volumes:
  reebdex-index:
