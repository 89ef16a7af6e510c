# Host front end (mpso-plan): see README.
