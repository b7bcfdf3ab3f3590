# shadecheck in a container: built from this repository as the README builds it, then installed
# as its Debian package into a slim Debian 12, with its run-time dependencies only.
#
#   docker build -t shadecheck .
#   docker run --rm -v "$PWD:/work" shadecheck lint shaders/
#
# docs/install.md says what the image holds.

# ---- Build: the packages scripts/setup.sh lists, the build, and the .deb --------------------------
FROM debian:12 AS build
WORKDIR /src
COPY . .
RUN scripts/setup.sh \
 && cd build \
 && cpack -G DEB \
 && mv shadecheck_*_amd64.deb /shadecheck.deb

# ---- Run: the package, and what apt-get installs for its Depends ---------------------------------
FROM debian:12-slim
COPY --from=build /shadecheck.deb /tmp/shadecheck.deb
RUN apt-get update \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends /tmp/shadecheck.deb \
 && rm -rf /var/lib/apt/lists/* /tmp/shadecheck.deb \
 && shadecheck --version
WORKDIR /work
ENTRYPOINT ["shadecheck"]
CMD ["help"]
