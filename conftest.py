"""Repository-wide pytest set-up: notebook kernels inherit these off-screen rendering settings."""

from lessons.headless import configure

configure()
