"""Codecs generated from contracts/ (do not edit; run `make generate`)."""
