# One router (official image), N workers and a master:
#   docker compose -f deploy/compose.yaml up --build --scale worker=4
# Results land in ./runs on the host.
services:
  router:
    image: eclipse/zenoh:latest
    command: ["-c", "/etc/zenoh/router.json5", "--listen", "tcp/0.0.0.0:7447"]
    volumes:
      - ./zenoh/router.json5:/etc/zenoh/router.json5:ro
    ports:
      - "7447:7447"

  worker:
    build:
      context: ..
      dockerfile: deploy/Dockerfile
    image: snakebot
    command: ["worker", "--connect", "tcp/router:7447"]
    depends_on: [router]
    stop_signal: SIGINT
    restart: unless-stopped

  master:
    image: snakebot
    command: ["master", "--island", "main", "--connect", "tcp/router:7447",
              "--config", "/opt/snakebot/configs/flat.toml", "--out", "/runs/flat"]
    depends_on: [router, worker]
    stop_signal: SIGINT
    volumes:
      - ../runs:/runs
