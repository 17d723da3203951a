#!/bin/sh
# Installs what densecorr needs on Debian 12 (run as root, or through sudo).
set -eu
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
apt-get install -y -q --no-install-recommends \
  build-essential cmake git ca-certificates \
  paraview paraview-dev python3-paraview \
  qtbase5-dev qttools5-dev libqt5svg5-dev libqt5x11extras5-dev \
  libqt5opengl5-dev qtxmlpatterns5-dev-tools \
  libhdf5-dev libnetcdf-dev libgdal-dev libgl2ps-dev libglew-dev \
  libexpat1-dev libfreetype-dev libjpeg-dev liblz4-dev liblzma-dev \
  libxml2-dev libopenmpi-dev openmpi-bin libpng-dev libtiff-dev libtheora-dev \
  libx11-dev zlib1g-dev libdouble-conversion-dev python3-mpi4py \
  libutfcpp-dev libavcodec-dev libavformat-dev libavutil-dev \
  libswscale-dev python3-dev python3-numpy libgl-dev libboost-dev \
  libcgal-dev libeigen3-dev libboost-graph-dev libgtest-dev libbenchmark-dev \
  libsuitesparse-dev libopenblas-dev \
  nlohmann-json3-dev xvfb xauth
