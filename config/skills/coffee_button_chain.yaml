# MLPS skill Button(z in R^4) as config/skills/coffee_button.yaml, on the coffee_button_chain
# family: half of its training episodes start with the hand holding the mug under the spout,
# where a push leaves it in make-coffee (config/families/coffee_button_chain.yaml says why).
# Train:  mlps_train --config config/skills/coffee_button_chain.yaml --profile fast --out runs/coffee_button_chain
base: coffee_button.yaml
family_config: ../families/coffee_button_chain.yaml
