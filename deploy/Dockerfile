# Image for snakebot masters and workers (the router uses the official eclipse/zenoh image).
#   docker build -f deploy/Dockerfile -t snakebot .
# The build context is the repository's root; .dockerignore keeps the virtual environment,
# run directories and git out of it. tests/deploy/test_docker_files.py builds the wheel from
# exactly the files copied here.
FROM python:3.11-slim
WORKDIR /opt/snakebot
COPY pyproject.toml README.md constraints.txt ./
COPY common ./common
COPY master ./master
COPY worker ./worker
COPY analysis ./analysis
COPY problems ./problems
COPY snakebot ./snakebot
COPY configs ./configs
COPY deploy ./deploy
COPY examples ./examples
# /runs belongs to the unprivileged user, so a named volume mounted there is writable.
# constraints.txt: the MuJoCo the project is tested on (a master refuses a worker that
# simulates with another, since their trials differ).
RUN pip install --no-cache-dir -c constraints.txt . && useradd --create-home snakebot \
    && mkdir /runs && chown snakebot /runs
USER snakebot
WORKDIR /home/snakebot
ENTRYPOINT ["snakebot"]
CMD ["--help"]
