# glossa_biomech: the FEM tongue in its vocal tract (issue 4). Not built yet.
