# One router (official image, the version of the eclipse-zenoh the project uses), N workers
# and a master:
#   docker compose -f deploy/compose.yaml up --build --scale worker=4
# The dashboard follows the run live at http://localhost:8050/ (it reads the results too).
# Results go to the named volume `runs` (owned by the image's unprivileged user); copy
# them out with `docker compose -f deploy/compose.yaml cp master:/runs ./runs`. A second
# `up` resumes the run (a finished one ends at once) instead of refusing its folder.
services:
  router:
    image: eclipse/zenoh:1.10.2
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
    entrypoint: ["sh", "-c"]
    command:
      - >-
        if [ -e /runs/flat/config.toml ];
        then exec snakebot master --resume /runs/flat --connect tcp/router:7447;
        else exec snakebot master --island main --connect tcp/router:7447
        --config /opt/snakebot/configs/flat.toml --out /runs/flat; fi
    depends_on: [router, worker]
    stop_signal: SIGINT
    volumes:
      - runs:/runs

  dashboard:
    image: snakebot
    command: ["dashboard", "--connect", "tcp/router:7447", "/runs", "--host", "0.0.0.0", "--port", "8050"]
    depends_on: [router, master]
    stop_signal: SIGINT
    ports:
      - "127.0.0.1:8050:8050"
    volumes:
      - runs:/runs:ro

volumes:
  runs:
