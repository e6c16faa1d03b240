"""Shared test helpers: the catalogue of example domains, spec texts, domain families."""
