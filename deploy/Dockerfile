# Image for snakebot masters and workers (the router uses the official eclipse/zenoh image).
#   docker build -f deploy/Dockerfile -t snakebot .
FROM python:3.11-slim
WORKDIR /opt/snakebot
COPY pyproject.toml README.md ./
COPY common ./common
COPY master ./master
COPY worker ./worker
COPY snakebot ./snakebot
COPY configs ./configs
COPY deploy ./deploy
COPY examples ./examples
RUN pip install --no-cache-dir . && useradd --create-home snakebot
USER snakebot
WORKDIR /home/snakebot
ENTRYPOINT ["snakebot"]
CMD ["--help"]
