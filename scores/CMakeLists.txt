# glossa_scores: phoneme score → λ-command ramps (issue 5). Not built yet.
