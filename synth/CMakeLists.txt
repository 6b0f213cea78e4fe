# glossa_synth: the pipeline joining scores, biomech and acoustics (issue 5). Not built yet.
