# The rocket twin in one image: Python 3.11, ROS 2 Jazzy from PyPI, the built workspace.
# Each compose service runs one node of the graph from this image (see compose.yaml).
# NOTE: no Docker engine runs on the project's machines; this file has not been built here.
FROM python:3.11-slim-bookworm
RUN apt-get update && apt-get install -y --no-install-recommends build-essential cmake make git \
    && rm -rf /var/lib/apt/lists/*
WORKDIR /twin
COPY requirements/ requirements/
COPY tools/ tools/
COPY Makefile pyproject.toml ./
RUN ./tools/setup_venv.sh
COPY ros2_ws/src ros2_ws/src
RUN make build
ENV ROS_AUTOMATIC_DISCOVERY_RANGE=SUBNET
# default: the whole graph through the project's launcher, like `make run`
CMD ["make", "run"]
