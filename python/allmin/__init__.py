"""allmin: simulator of the allmin musculoskeletal all-body model.

    >>> import allmin
    >>> model = allmin.Model.load()          # the bundled allmin model
    >>> model.n_dofs, model.dof_names[:2]
"""
from ._allmin import Model, ModelError, bundled_model_path, __version__

__all__ = ["Model", "ModelError", "bundled_model_path", "__version__"]
