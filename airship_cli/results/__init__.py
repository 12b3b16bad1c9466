"""Result files (HDF5), written atomically and read back into the same objects (the record types of
:mod:`airship_cli.results.records`); the sink of the data flow: results imports no producer."""

from airship_cli.lazy import lazy_exports

__getattr__, __dir__, __all__ = lazy_exports(__name__, {
    "airship_cli.results.hdf5": ("SCHEMA_VERSION", "write_result"),
    "airship_cli.results.registry": ("read_any", "read_result"),
})
