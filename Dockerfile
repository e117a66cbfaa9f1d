# The companion service image: runtime dependencies only, non-root.
#   docker build -t fisra-companion .
#   docker run --rm -p 14550:14550/udp fisra-companion
# With a GDL90 receiver on the network, or readsb on the host (docs/receivers.md):
#   docker run --rm --network host fisra-companion --udp 14550 --receiver gdl90:// --receiver beast://127.0.0.1
FROM python:3.11-slim

ENV PYTHONDONTWRITEBYTECODE=1 PYTHONUNBUFFERED=1 PIP_NO_CACHE_DIR=1

WORKDIR /opt/fisra
# pymavlink builds its C extension when no wheel fits; slim has no compiler.
RUN apt-get update \
 && apt-get install -y --no-install-recommends gcc libc6-dev libxml2-dev libxslt1-dev \
 && rm -rf /var/lib/apt/lists/*
COPY pyproject.toml README.md ./
COPY fisra_companion ./fisra_companion
COPY sim ./sim
COPY configs ./configs
RUN pip install . \
 && apt-get purge -y gcc libc6-dev && apt-get autoremove -y

RUN useradd --system --uid 10001 --home-dir /nonexistent --shell /usr/sbin/nologin fisra
USER fisra

EXPOSE 14550/udp 4000/udp
ENTRYPOINT ["fisra-companion"]
CMD ["--udp", "14550"]
