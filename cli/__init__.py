"""The btsynth command-line front end: parses arguments, calls the library, prints."""
