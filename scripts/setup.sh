#!/usr/bin/env bash
# Installs what building and running Ultraport needs on Debian 12, only where it is missing:
# a C/C++ toolchain (for the FLIP image metric used by the tests), the Vulkan loader and Mesa's software
# Vulkan driver (lavapipe, so rendering works without a GPU), the X libraries of the viewer's window
# with Xvfb and xdotool for its test, ffmpeg (playback's videos), nginx (a cache in front of the Primum
# Tabularium in its test), nats-server (Ermes between processes), nodejs (the glTF Validator on exported files), and a Rust toolchain through rustup.
# Safe to run again: it checks before it installs.
set -euo pipefail

need=()
command -v cc >/dev/null 2>&1 || need+=(build-essential)
command -v c++ >/dev/null 2>&1 || need+=(g++)
command -v pkg-config >/dev/null 2>&1 || need+=(pkg-config)
command -v curl >/dev/null 2>&1 || need+=(curl ca-certificates)
dpkg -s libvulkan1 >/dev/null 2>&1 || need+=(libvulkan1)
dpkg -s mesa-vulkan-drivers >/dev/null 2>&1 || need+=(mesa-vulkan-drivers)
# The viewer's window (winit loads these X libraries at run time) and its test under a virtual X
# server with injected keys.
# ffmpeg: `play --video` encodes through it, and its tests read the video back with ffprobe.
command -v ffmpeg >/dev/null 2>&1 || need+=(ffmpeg)
# nginx: the Primum Tabularium's cache test puts a real reverse cache in front of the server (the test
# starts its own nginx on a free loopback port; the Debian service is not used).
[ -x /usr/sbin/nginx ] || need+=(nginx-light)
# nats-server: Ermes over NATS, tested against a real server the tests start on free loopback ports.
command -v nats-server >/dev/null 2>&1 || [ -x /usr/sbin/nats-server ] || need+=(nats-server)
# nodejs: runs the Khronos glTF Validator (vendored in tests/assets/tools) on what `export` writes.
command -v node >/dev/null 2>&1 || need+=(nodejs)
for p in libxkbcommon-x11-0 libxcursor1 libxrandr2 libxi6 xvfb xdotool; do
  dpkg -s "$p" >/dev/null 2>&1 || need+=("$p")
done

if [ ${#need[@]} -gt 0 ]; then
  echo "setup: installing ${need[*]}" >&2
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${need[@]}"
fi

if ! command -v cargo >/dev/null 2>&1; then
  if [ -x "$HOME/.cargo/bin/cargo" ]; then
    export PATH="$HOME/.cargo/bin:$PATH"
  else
    echo "setup: installing the Rust toolchain with rustup" >&2
    curl --proto '=https' --tlsv1.2 -sSf https://sh.rustup.rs | sh -s -- -y --profile minimal -c rustfmt,clippy
    export PATH="$HOME/.cargo/bin:$PATH"
  fi
fi

# Mesa's drivers complain on every start when no session runtime directory exists (headless CI).
if [ -z "${XDG_RUNTIME_DIR:-}" ]; then
  export XDG_RUNTIME_DIR="/tmp/ultraport-runtime-$(id -u)"
  mkdir -p "$XDG_RUNTIME_DIR" && chmod 700 "$XDG_RUNTIME_DIR"
fi
