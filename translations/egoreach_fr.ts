<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="fr_FR">
<context>
    <name>ProgressReport</name>
    <message>
        <source>%1 dB</source>
        <translation>%1 dB</translation>
    </message>
    <message>
        <source>below %1</source>
        <translation>inférieur à %1</translation>
    </message>
    <message>
        <source>above %1</source>
        <translation>supérieur à %1</translation>
    </message>
    <message>
        <source>%1 ± %2 dB</source>
        <translation>%1 ± %2 dB</translation>
    </message>
    <message>
        <source>Progress report of %1</source>
        <translation>Rapport d’évolution de %1</translation>
    </message>
    <message>
        <source>EgoReach %1 – progress report</source>
        <translation>EgoReach %1 – rapport d’évolution</translation>
    </message>
    <message>
        <source>Generated %1</source>
        <translation>Généré le %1</translation>
    </message>
    <message>
        <source>Page %1 of %2</source>
        <translation>Page %1 sur %2</translation>
    </message>
    <message>
        <source>Identified: contains the patient&apos;s name</source>
        <translation>Identifié : contient le nom du patient</translation>
    </message>
    <message>
        <source>Pseudonymised</source>
        <translation>Pseudonymisé</translation>
    </message>
    <message>
        <source>Patient %1</source>
        <translation>Patient %1</translation>
    </message>
    <message>
        <source>Period %1 to %2</source>
        <translation>Période du %1 au %2</translation>
    </message>
    <message>
        <source>Progress report</source>
        <translation>Rapport d’évolution</translation>
    </message>
    <message>
        <source>Patient: %1</source>
        <translation>Patient : %1</translation>
    </message>
    <message>
        <source>Name: %1</source>
        <translation>Nom : %1</translation>
    </message>
    <message>
        <source>Birth year: %1</source>
        <translation>Année de naissance : %1</translation>
    </message>
    <message>
        <source>Affected side: %1</source>
        <translation>Côté atteint : %1</translation>
    </message>
    <message>
        <source>Reporting period: %1 to %2</source>
        <translation>Période couverte : du %1 au %2</translation>
    </message>
    <message>
        <source>Sessions in the period: %1</source>
        <translation>Séances de la période : %1</translation>
    </message>
    <message>
        <source>Prescription and gain policy</source>
        <translation>Prescription et politique de gain</translation>
    </message>
    <message>
        <source>No program was prescribed during the period.</source>
        <translation>Aucun programme n’a été prescrit pendant la période.</translation>
    </message>
    <message>
        <source>%1 (from %2%3)</source>
        <translation>%1 (depuis le %2%3)</translation>
    </message>
    <message>
        <source>, active</source>
        <translation>, actif</translation>
    </message>
    <message>
        <source>, ended</source>
        <translation>, terminé</translation>
    </message>
    <message>
        <source>Games: %1; %2 sessions per week, %3 trials per session.</source>
        <translation>Jeux : %1 ; %2 séances par semaine, %3 essais par séance.</translation>
    </message>
    <message>
        <source>Gain policy: %1, starting at %2; limits %3 to %4 (the games never leave them).</source>
        <translation>Politique de gain : %1, départ à %2 ; limites de %3 à %4 (les jeux ne les quittent jamais).</translation>
    </message>
    <message>
        <source>Distortion: %1.</source>
        <translation>Distorsion : %1.</translation>
    </message>
    <message>
        <source>Sessions</source>
        <translation>Séances</translation>
    </message>
    <message>
        <source>No session in the period.</source>
        <translation>Aucune séance dans la période.</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <source>#</source>
        <translation>n°</translation>
    </message>
    <message>
        <source>Date</source>
        <translation>Date</translation>
    </message>
    <message>
        <source>Game</source>
        <translation>Jeu</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>État</translation>
    </message>
    <message>
        <source>Trials</source>
        <translation>Essais</translation>
    </message>
    <message>
        <source>Success</source>
        <translation>Réussite</translation>
    </message>
    <message>
        <source>Gain</source>
        <translation>Gain</translation>
    </message>
    <message>
        <source>Movement time (s)</source>
        <translation>Durée du mouvement (s)</translation>
    </message>
    <message>
        <source>SPARC</source>
        <translation>SPARC</translation>
    </message>
    <message>
        <source>Detection threshold (JND) of each sign</source>
        <translation>Seuil de détection (JND) de chaque signe</translation>
    </message>
    <message>
        <source>No calibration in the period.</source>
        <translation>Aucune calibration dans la période.</translation>
    </message>
    <message>
        <source>Amplification and hindrance: the maximum-likelihood fit on every answer of that sign, ± its standard error; a bound when the answers do not locate the JND. Stored: the estimate the gain policy uses.</source>
        <translation>Amplification et freinage : l’ajustement du maximum de vraisemblance sur toutes les réponses de ce signe, ± son erreur type ; une borne quand les réponses ne situent pas le JND. Enregistré : l’estimation qu’utilise la politique de gain.</translation>
    </message>
    <message>
        <source>Method</source>
        <translation>Méthode</translation>
    </message>
    <message>
        <source>Stored</source>
        <translation>Enregistré</translation>
    </message>
    <message>
        <source>Amplification</source>
        <translation>Amplification</translation>
    </message>
    <message>
        <source>Hindrance</source>
        <translation>Freinage</translation>
    </message>
    <message>
        <source>Answers</source>
        <translation>Réponses</translation>
    </message>
    <message>
        <source>Charts</source>
        <translation>Graphiques</translation>
    </message>
    <message>
        <source>Gain and JND over the sessions</source>
        <translation>Gain et JND au fil des séances</translation>
    </message>
    <message>
        <source>dB</source>
        <translation>dB</translation>
    </message>
    <message>
        <source>session gain</source>
        <translation>gain de la séance</translation>
    </message>
    <message>
        <source>JND (stored)</source>
        <translation>JND (enregistré)</translation>
    </message>
    <message>
        <source>Success rate</source>
        <translation>Taux de réussite</translation>
    </message>
    <message>
        <source>success (%)</source>
        <translation>réussite (%)</translation>
    </message>
    <message>
        <source>success rate</source>
        <translation>taux de réussite</translation>
    </message>
    <message>
        <source>Smoothness (SPARC, closer to 0 is smoother)</source>
        <translation>Fluidité (SPARC, plus proche de 0 = plus fluide)</translation>
    </message>
    <message>
        <source>mean SPARC</source>
        <translation>SPARC moyen</translation>
    </message>
    <message>
        <source>Movement time</source>
        <translation>Durée du mouvement</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>durée (s)</translation>
    </message>
    <message>
        <source>mean movement time</source>
        <translation>durée moyenne du mouvement</translation>
    </message>
    <message>
        <source>Questionnaires and clinical scores</source>
        <translation>Questionnaires et scores cliniques</translation>
    </message>
    <message>
        <source>No questionnaire or clinical score in the period.</source>
        <translation>Aucun questionnaire ni score clinique dans la période.</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>%1 (%2, version %3)</source>
        <translation>%1 (%2, version %3)</translation>
    </message>
    <message>
        <source>%1 side</source>
        <translation>côté %1</translation>
    </message>
    <message>
        <source>range %1</source>
        <translation>étendue %1</translation>
    </message>
    <message>
        <source>Unconfirmed: %1</source>
        <translation>Non confirmé : %1</translation>
    </message>
    <message>
        <source>%1 further scales are in the CSV and FHIR exports.</source>
        <translation>%1 autres échelles figurent dans les exports CSV et FHIR.</translation>
    </message>
    <message>
        <source>Assessment and plan</source>
        <translation>Bilan et plan</translation>
    </message>
    <message>
        <source>Assessment</source>
        <translation>Bilan</translation>
    </message>
    <message>
        <source>Plan</source>
        <translation>Plan</translation>
    </message>
    <message>
        <source>Role: %1</source>
        <translation>Rôle : %1</translation>
    </message>
    <message>
        <source>Date:</source>
        <translation>Date :</translation>
    </message>
    <message>
        <source>Signature:</source>
        <translation>Signature :</translation>
    </message>
</context>
<context>
    <name>egoreach::ui</name>
    <message>
        <source>%1 dB (×%2)</source>
        <translation>%1 dB (×%2)</translation>
    </message>
    <message>
        <source>left</source>
        <translation>gauche</translation>
    </message>
    <message>
        <source>right</source>
        <translation>droit</translation>
    </message>
    <message>
        <source>both</source>
        <translation>les deux</translation>
    </message>
    <message>
        <source>none</source>
        <translation>aucun</translation>
    </message>
    <message>
        <source>left-handed</source>
        <translation>gaucher</translation>
    </message>
    <message>
        <source>right-handed</source>
        <translation>droitier</translation>
    </message>
    <message>
        <source>ambidextrous</source>
        <translation>ambidextre</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>inconnu</translation>
    </message>
    <message>
        <source>female</source>
        <translation>femme</translation>
    </message>
    <message>
        <source>male</source>
        <translation>homme</translation>
    </message>
    <message>
        <source>other</source>
        <translation>autre</translation>
    </message>
    <message>
        <source>80 % of the JND (unnoticed help)</source>
        <translation>80 % du JND (aide non perçue)</translation>
    </message>
    <message>
        <source>performance-based</source>
        <translation>selon la performance</translation>
    </message>
    <message>
        <source>fixed gain</source>
        <translation>gain fixe</translation>
    </message>
    <message>
        <source>administrator</source>
        <translation>administrateur</translation>
    </message>
    <message>
        <source>therapist</source>
        <translation>thérapeute</translation>
    </message>
    <message>
        <source>patient kiosk</source>
        <translation>borne patient</translation>
    </message>
    <message>
        <source>running</source>
        <translation>en cours</translation>
    </message>
    <message>
        <source>completed</source>
        <translation>terminée</translation>
    </message>
    <message>
        <source>stopped</source>
        <translation>arrêtée</translation>
    </message>
    <message>
        <source>interrupted</source>
        <translation>interrompue</translation>
    </message>
    <message>
        <source>Give the program a name.</source>
        <translation>Donnez un nom au programme.</translation>
    </message>
    <message>
        <source>Choose at least one game.</source>
        <translation>Choisissez au moins un jeu.</translation>
    </message>
    <message>
        <source>Between 1 and 21 sessions a week.</source>
        <translation>Entre 1 et 21 séances par semaine.</translation>
    </message>
    <message>
        <source>Between 1 and 1000 trials a session.</source>
        <translation>Entre 1 et 1000 essais par séance.</translation>
    </message>
    <message>
        <source>Choose a gain policy.</source>
        <translation>Choisissez une politique de gain.</translation>
    </message>
    <message>
        <source>Between -20 and +20 dB.</source>
        <translation>Entre -20 et +20 dB.</translation>
    </message>
    <message>
        <source>The lowest gain is a hindrance limit: 0 dB or below.</source>
        <translation>Le gain le plus bas est une limite de freinage : 0 dB ou moins.</translation>
    </message>
    <message>
        <source>The highest gain is an amplification limit: 0 dB or above.</source>
        <translation>Le gain le plus haut est une limite d&apos;amplification : 0 dB ou plus.</translation>
    </message>
    <message>
        <source>The gain must lie within the safety limits (%1 to %2).</source>
        <translation>Le gain doit rester dans les limites de sécurité (%1 à %2).</translation>
    </message>
    <message>
        <source>This policy needs the patient&apos;s JND: calibrate the patient first.</source>
        <translation>Cette politique a besoin du JND du patient : calibrez d’abord le patient.</translation>
    </message>
    <message>
        <source>The gain %1 is above the patient&apos;s JND (%2): the patient will probably notice the distortion.</source>
        <translation>Le gain %1 dépasse le JND du patient (%2) : le patient remarquera probablement la distorsion.</translation>
    </message>
    <message>
        <source>The highest gain allowed (%1) is above the patient&apos;s JND (%2).</source>
        <translation>Le gain maximal autorisé (%1) dépasse le JND du patient (%2).</translation>
    </message>
    <message>
        <source>The safety limits cut the policy&apos;s gain: it proposes %1, the limits allow at most %2.</source>
        <translation>Les limites de sécurité réduisent le gain de la politique : elle propose %1, les limites permettent au plus %2.</translation>
    </message>
    <message>
        <source>The safety limits leave a single gain: a performance-based policy cannot adapt it.</source>
        <translation>Les limites de sécurité ne laissent qu’un seul gain : une politique selon la performance ne peut pas l’adapter.</translation>
    </message>
    <message>
        <source>Restoring the database…</source>
        <translation>Restauration de la base…</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>échouée</translation>
    </message>
    <message>
        <source>planned</source>
        <translation>planifiée</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>annulée</translation>
    </message>
    <message>
        <source>exponential, near the body</source>
        <translation>exponentielle, près du corps</translation>
    </message>
    <message>
        <source>cosine, near the body</source>
        <translation>cosinus, près du corps</translation>
    </message>
    <message>
        <source>uniform gain</source>
        <translation>gain uniforme</translation>
    </message>
    <message>
        <source>Choose a distortion function.</source>
        <translation>Choisissez une fonction de distorsion.</translation>
    </message>
    <message>
        <source>Between -%1 and +%1 m.</source>
        <translation>Entre -%1 et +%1 m.</translation>
    </message>
    <message>
        <source>Between -%1 and +%1.</source>
        <translation>Entre -%1 et +%1.</translation>
    </message>
    <message>
        <source>Between %1 and %2 m.</source>
        <translation>Entre %1 et %2 m.</translation>
    </message>
    <message>
        <source>The gain policies adapt a uniform gain: an exponential or cosine distortion takes the fixed policy.</source>
        <translation>Les politiques de gain adaptent un gain uniforme : une distorsion exponentielle ou cosinus prend la politique fixe.</translation>
    </message>
    <message>
        <source>An exponential or cosine distortion has no uniform gain: set it to 0 dB.</source>
        <translation>Une distorsion exponentielle ou cosinus n’a pas de gain uniforme : mettez-le à 0 dB.</translation>
    </message>
    <message>
        <source>A strength of 0 leaves the movement as it is.</source>
        <translation>Une force de 0 laisse le mouvement tel quel.</translation>
    </message>
    <message>
        <source>The cosine strength %1 m is beyond the action range / pi (%2 m): the displayed hand will move backwards while the real hand moves forwards.</source>
        <translation>La force cosinus %1 m dépasse la portée d’action / pi (%2 m) : la main affichée reculera pendant que la main réelle avance.</translation>
    </message>
    <message>
        <source>The distortion amplifies the movement but the safety limits allow no amplification (highest gain %1).</source>
        <translation>La distorsion amplifie le mouvement mais les limites de sécurité n’autorisent aucune amplification (gain le plus haut %1).</translation>
    </message>
    <message>
        <source>The distortion hinders the movement but the safety limits allow no hindrance (lowest gain %1).</source>
        <translation>La distorsion freine le mouvement mais les limites de sécurité n’autorisent aucun freinage (gain le plus bas %1).</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::AdminPage</name>
    <message>
        <source>Administration</source>
        <translation>Administration</translation>
    </message>
    <message>
        <source>&amp;Accounts</source>
        <translation>&amp;Comptes</translation>
    </message>
    <message>
        <source>Audit &amp;log</source>
        <translation>&amp;Journal d’audit</translation>
    </message>
    <message>
        <source>&amp;Database</source>
        <translation>&amp;Base de données</translation>
    </message>
    <message>
        <source>Accounts</source>
        <translation>Comptes</translation>
    </message>
    <message>
        <source>&amp;Unlock the selected account</source>
        <translation>&amp;Déverrouiller le compte choisi</translation>
    </message>
    <message>
        <source>New account</source>
        <translation>Nouveau compte</translation>
    </message>
    <message>
        <source>User &amp;name:</source>
        <translation>&amp;Nom d’utilisateur :</translation>
    </message>
    <message>
        <source>&amp;Full name:</source>
        <translation>Nom &amp;complet :</translation>
    </message>
    <message>
        <source>&amp;Role:</source>
        <translation>&amp;Rôle :</translation>
    </message>
    <message>
        <source>&amp;Password:</source>
        <translation>&amp;Mot de passe :</translation>
    </message>
    <message>
        <source>Kiosk&apos;s &amp;patient:</source>
        <translation>&amp;Patient de la borne :</translation>
    </message>
    <message>
        <source>&amp;Create the account</source>
        <translation>&amp;Créer le compte</translation>
    </message>
    <message>
        <source>%1 is unlocked.</source>
        <translation>%1 est déverrouillé.</translation>
    </message>
    <message>
        <source>Filter by user</source>
        <translation>Filtrer par utilisateur</translation>
    </message>
    <message>
        <source>Filter by patient number</source>
        <translation>Filtrer par numéro de patient</translation>
    </message>
    <message>
        <source>Only between these &amp;dates</source>
        <translation>Seulement entre ces &amp;dates</translation>
    </message>
    <message>
        <source>From</source>
        <translation>Du</translation>
    </message>
    <message>
        <source>To (inclusive)</source>
        <translation>Au (inclus)</translation>
    </message>
    <message>
        <source>&amp;User:</source>
        <translation>&amp;Utilisateur :</translation>
    </message>
    <message>
        <source>&amp;Patient number:</source>
        <translation>Numéro du &amp;patient :</translation>
    </message>
    <message>
        <source>From / to:</source>
        <translation>Du / au :</translation>
    </message>
    <message>
        <source>Audit log</source>
        <translation>Journal d’audit</translation>
    </message>
    <message>
        <source>&amp;Back up…</source>
        <translation>&amp;Sauvegarder…</translation>
    </message>
    <message>
        <source>&amp;Restore…</source>
        <translation>&amp;Restaurer…</translation>
    </message>
    <message>
        <source>&amp;Check the database</source>
        <translation>&amp;Vérifier la base</translation>
    </message>
    <message>
        <source>Back up the database to</source>
        <translation>Sauvegarder la base dans</translation>
    </message>
    <message>
        <source>SQLite (*.sqlite)</source>
        <translation>SQLite (*.sqlite)</translation>
    </message>
    <message>
        <source>Backed up to %1.</source>
        <translation>Sauvegardé dans %1.</translation>
    </message>
    <message>
        <source>Restore the database from</source>
        <translation>Restaurer la base depuis</translation>
    </message>
    <message>
        <source>Restore</source>
        <translation>Restaurer</translation>
    </message>
    <message>
        <source>The database&apos;s content will be replaced by the backup %1. Everyone must sign in again. Continue?</source>
        <translation>Le contenu de la base sera remplacé par la sauvegarde %1. Chacun devra se reconnecter. Continuer ?</translation>
    </message>
    <message>
        <source>User name</source>
        <translation>Nom d’utilisateur</translation>
    </message>
    <message>
        <source>Full name</source>
        <translation>Nom complet</translation>
    </message>
    <message>
        <source>Role</source>
        <translation>Rôle</translation>
    </message>
    <message>
        <source>Patient</source>
        <translation>Patient</translation>
    </message>
    <message>
        <source>State</source>
        <translation>État</translation>
    </message>
    <message>
        <source>inactive</source>
        <translation>inactif</translation>
    </message>
    <message>
        <source>locked</source>
        <translation>verrouillé</translation>
    </message>
    <message>
        <source>active</source>
        <translation>actif</translation>
    </message>
    <message>
        <source>(none: staff account)</source>
        <translation>(aucun : compte du personnel)</translation>
    </message>
    <message>
        <source>Database: %1</source>
        <translation>Base de données : %1</translation>
    </message>
    <message>
        <source>Enter a user name.</source>
        <translation>Saisissez un nom d’utilisateur.</translation>
    </message>
    <message>
        <source>Enter the person&apos;s name.</source>
        <translation>Saisissez le nom de la personne.</translation>
    </message>
    <message>
        <source>Choose a role.</source>
        <translation>Choisissez un rôle.</translation>
    </message>
    <message>
        <source>The password needs at least %1 characters.</source>
        <translation>Le mot de passe doit avoir au moins %1 caractères.</translation>
    </message>
    <message>
        <source>A kiosk account belongs to one patient.</source>
        <translation>Un compte de borne appartient à un patient.</translation>
    </message>
    <message>
        <source>Only a kiosk account belongs to a patient.</source>
        <translation>Seul un compte de borne appartient à un patient.</translation>
    </message>
    <message>
        <source>This user name is already taken.</source>
        <translation>Ce nom d’utilisateur est déjà pris.</translation>
    </message>
    <message>
        <source>Account %1 created.</source>
        <translation>Compte %1 créé.</translation>
    </message>
    <message>
        <source>Backing up the database…</source>
        <translation>Sauvegarde de la base…</translation>
    </message>
    <message>
        <source>Checking the database…</source>
        <translation>Vérification de la base…</translation>
    </message>
    <message>
        <source>The database is intact (schema version %1).</source>
        <translation>La base est intacte (version du schéma %1).</translation>
    </message>
    <message>
        <source>The database has problems:</source>
        <translation>La base a des problèmes :</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::AuditLogModel</name>
    <message>
        <source>When</source>
        <translation>Quand</translation>
    </message>
    <message>
        <source>Who</source>
        <translation>Qui</translation>
    </message>
    <message>
        <source>Action</source>
        <translation>Action</translation>
    </message>
    <message>
        <source>Table</source>
        <translation>Table</translation>
    </message>
    <message>
        <source>Row</source>
        <translation>Ligne</translation>
    </message>
    <message>
        <source>Patient</source>
        <translation>Patient</translation>
    </message>
    <message>
        <source>Details</source>
        <translation>Détails</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::CalibrationPage</name>
    <message>
        <source>%1: no answers</source>
        <translation>%1 : aucune réponse</translation>
    </message>
    <message>
        <source>%1: below %2 (%3 answers; every level presented was noticed)</source>
        <translation>%1 : sous %2 (%3 réponses ; chaque niveau présenté a été remarqué)</translation>
    </message>
    <message>
        <source>%1: above %2 (%3 answers; no level presented was noticed)</source>
        <translation>%1 : au-dessus de %2 (%3 réponses ; aucun niveau présenté n’a été remarqué)</translation>
    </message>
    <message>
        <source>%1: %2 ± %3 dB (%4 answers)</source>
        <translation>%1 : %2 ± %3 dB (%4 réponses)</translation>
    </message>
    <message>
        <source>Output of the calibration game</source>
        <translation>Sortie du jeu de calibration</translation>
    </message>
    <message>
        <source>Answers and fitted psychometric curves</source>
        <translation>Réponses et courbes psychométriques ajustées</translation>
    </message>
    <message>
        <source>Calibration of %1</source>
        <translation>Calibration de %1</translation>
    </message>
    <message>
        <source>No calibration yet.</source>
        <translation>Pas encore de calibration.</translation>
    </message>
    <message>
        <source>Calibrated %1. JND fitted on every answer:
%2
%3</source>
        <translation>Calibré le %1. JND ajusté sur toutes les réponses :
%2
%3</translation>
    </message>
    <message>
        <source>Amplification</source>
        <translation>Amplification</translation>
    </message>
    <message>
        <source>Hindrance</source>
        <translation>Freinage</translation>
    </message>
    <message>
        <source>Share of answers “I noticed a distortion”</source>
        <translation>Part des réponses « J’ai remarqué une distorsion »</translation>
    </message>
    <message>
        <source>Distortion |gain| (dB)</source>
        <translation>Distorsion |gain| (dB)</translation>
    </message>
    <message>
        <source>P(noticed)</source>
        <translation>P(remarquée)</translation>
    </message>
    <message>
        <source>%1 answers</source>
        <translation>Réponses : %1</translation>
    </message>
    <message>
        <source>%1 fit</source>
        <translation>Ajustement : %1</translation>
    </message>
    <message>
        <source>Where the calibration is played</source>
        <translation>Où la calibration est jouée</translation>
    </message>
    <message>
        <source>&amp;Start the calibration</source>
        <translation>&amp;Démarrer la calibration</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::DatabaseLocationForm</name>
    <message>
        <source>Database location (used at the next start)</source>
        <translation>Emplacement de la base (utilisé au prochain démarrage)</translation>
    </message>
    <message>
        <source>SQLite file on this computer</source>
        <translation>Fichier SQLite sur cet ordinateur</translation>
    </message>
    <message>
        <source>PostgreSQL server (several workstations)</source>
        <translation>Serveur PostgreSQL (plusieurs postes)</translation>
    </message>
    <message>
        <source>Keep the password in this user&apos;s password file (%1), readable by this user only</source>
        <translation>Garder le mot de passe dans le fichier de mots de passe de cet utilisateur (%1), lisible par lui seul</translation>
    </message>
    <message>
        <source>&amp;Kind:</source>
        <translation>&amp;Type :</translation>
    </message>
    <message>
        <source>SQLite &amp;file:</source>
        <translation>&amp;Fichier SQLite :</translation>
    </message>
    <message>
        <source>&amp;Server:</source>
        <translation>&amp;Serveur :</translation>
    </message>
    <message>
        <source>P&amp;ort:</source>
        <translation>P&amp;ort :</translation>
    </message>
    <message>
        <source>Database &amp;name:</source>
        <translation>&amp;Nom de la base :</translation>
    </message>
    <message>
        <source>&amp;User:</source>
        <translation>&amp;Utilisateur :</translation>
    </message>
    <message>
        <source>&amp;Password:</source>
        <translation>Mot de &amp;passe :</translation>
    </message>
    <message>
        <source>&amp;Test connection</source>
        <translation>&amp;Tester la connexion</translation>
    </message>
    <message>
        <source>S&amp;witch to this database</source>
        <translation>&amp;Passer à cette base</translation>
    </message>
    <message>
        <source>The stored PostgreSQL connection held a password: it was removed from the settings. Give the password below and keep it in the password file, or set PGPASSWORD, then test the connection.</source>
        <translation>La connexion PostgreSQL enregistrée contenait un mot de passe : il a été retiré des réglages. Indiquez le mot de passe ci-dessous et gardez-le dans le fichier de mots de passe, ou définissez PGPASSWORD, puis testez la connexion.</translation>
    </message>
    <message>
        <source>The stored PostgreSQL connection could not be read and was removed: enter the server again.</source>
        <translation>La connexion PostgreSQL enregistrée était illisible et a été retirée : saisissez de nouveau le serveur.</translation>
    </message>
    <message>
        <source>Enter the server&apos;s name or address.</source>
        <translation>Saisissez le nom ou l’adresse du serveur.</translation>
    </message>
    <message>
        <source>A server name has no spaces, quotes, &apos;;&apos;, &apos;=&apos; or &apos;/&apos;.</source>
        <translation>Un nom de serveur n’a ni espace, ni guillemet, ni « ; », « = » ou « / ».</translation>
    </message>
    <message>
        <source>A port is a number from 1 to 65535 (usually 5432).</source>
        <translation>Un port est un nombre de 1 à 65535 (en général 5432).</translation>
    </message>
    <message>
        <source>Enter the database&apos;s name.</source>
        <translation>Saisissez le nom de la base.</translation>
    </message>
    <message>
        <source>A database name has no spaces, quotes, &apos;;&apos;, &apos;=&apos; or &apos;/&apos;.</source>
        <translation>Un nom de base n’a ni espace, ni guillemet, ni « ; », « = » ou « / ».</translation>
    </message>
    <message>
        <source>Enter the user the workstation connects as.</source>
        <translation>Saisissez l’utilisateur sous lequel ce poste se connecte.</translation>
    </message>
    <message>
        <source>A user name has no spaces, quotes, &apos;;&apos;, &apos;=&apos; or &apos;/&apos;.</source>
        <translation>Un nom d’utilisateur n’a ni espace, ni guillemet, ni « ; », « = » ou « / ».</translation>
    </message>
    <message>
        <source>A password has no line break.</source>
        <translation>Un mot de passe n’a pas de saut de ligne.</translation>
    </message>
    <message>
        <source>Enter the password to keep.</source>
        <translation>Saisissez le mot de passe à garder.</translation>
    </message>
    <message>
        <source>Correct the fields marked above.</source>
        <translation>Corrigez les champs signalés ci-dessus.</translation>
    </message>
    <message>
        <source>Connecting to %1…</source>
        <translation>Connexion à %1…</translation>
    </message>
    <message>
        <source>The connection failed: %1</source>
        <translation>La connexion a échoué : %1</translation>
    </message>
    <message>
        <source>Connected. The database is empty: the next start sets up a new clinic in it (its first administrator, or the demonstration clinic).</source>
        <translation>Connecté. La base est vide : le prochain démarrage y crée une nouvelle clinique (son premier administrateur, ou la clinique de démonstration).</translation>
    </message>
    <message>
        <source>Connected. The database is at schema version %1: the next start migrates it to version %2, keeping every row. Back it up first.</source>
        <translation>Connecté. La base est à la version de schéma %1 : le prochain démarrage la migre vers la version %2 en gardant chaque ligne. Sauvegardez-la d’abord.</translation>
    </message>
    <message>
        <source>Connected. The database is at schema version %1, this build&apos;s.</source>
        <translation>Connecté. La base est à la version de schéma %1, celle de cette version du logiciel.</translation>
    </message>
    <message>
        <source>Test the connection first.</source>
        <translation>Testez d’abord la connexion.</translation>
    </message>
    <message>
        <source>The password could not be kept: %1</source>
        <translation>Le mot de passe n’a pas pu être gardé : %1</translation>
    </message>
    <message>
        <source>Saved: the dashboard opens %1 at its next start.</source>
        <translation>Enregistré : le tableau de bord ouvre %1 à son prochain démarrage.</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::ExportDialog</name>
    <message>
        <source>Export %1</source>
        <translation>Exporter %1</translation>
    </message>
    <message>
        <source>Progress report (PDF)</source>
        <translation>Rapport d’évolution (PDF)</translation>
    </message>
    <message>
        <source>Tables (CSV, a new folder)</source>
        <translation>Tableaux (CSV, un nouveau dossier)</translation>
    </message>
    <message>
        <source>FHIR R4 bundle (JSON)</source>
        <translation>Bundle FHIR R4 (JSON)</translation>
    </message>
    <message>
        <source>&amp;Format:</source>
        <translation>&amp;Format :</translation>
    </message>
    <message>
        <source>&amp;To:</source>
        <translation>&amp;Au :</translation>
    </message>
    <message>
        <source>Identity:</source>
        <translation>Identité :</translation>
    </message>
    <message>
        <source>Empty: a box to write in on the printed report</source>
        <translation>Vide : un cadre à remplir sur le rapport imprimé</translation>
    </message>
    <message>
        <source>&amp;Assessment:</source>
        <translation>&amp;Bilan :</translation>
    </message>
    <message>
        <source>&amp;Plan:</source>
        <translation>&amp;Plan :</translation>
    </message>
    <message>
        <source>&amp;Browse…</source>
        <translation>Pa&amp;rcourir…</translation>
    </message>
    <message>
        <source>&amp;Save to:</source>
        <translation>&amp;Enregistrer dans :</translation>
    </message>
    <message>
        <source>Save to</source>
        <translation>Enregistrer dans</translation>
    </message>
    <message>
        <source>&amp;Export</source>
        <translation>E&amp;xporter</translation>
    </message>
    <message>
        <source>Export to</source>
        <translation>Exporter vers</translation>
    </message>
    <message>
        <source>Only staff can export patient data.</source>
        <translation>Seul le personnel peut exporter les données des patients.</translation>
    </message>
    <message>
        <source>The period starts after it ends.</source>
        <translation>La période commence après sa fin.</translation>
    </message>
    <message>
        <source>Choose where to save the export.</source>
        <translation>Choisissez où enregistrer l’export.</translation>
    </message>
    <message>
        <source>Exporting %1…</source>
        <translation>Export de %1…</translation>
    </message>
    <message>
        <source>The export failed, nothing was written to %1: %2</source>
        <translation>L’export a échoué, rien n’a été écrit dans %1 : %2</translation>
    </message>
    <message>
        <source>Exported the progress report of %1 to %2 (%3 pages).</source>
        <translation>Rapport d’évolution de %1 exporté vers %2 (%3 pages).</translation>
    </message>
    <message>
        <source>Exported %1 to %2.</source>
        <translation>%1 exporté vers %2.</translation>
    </message>
    <message>
        <source>Fro&amp;m:</source>
        <translation>D&amp;u :</translation>
    </message>
    <message>
        <source>Include the patient&apos;s &amp;name (identified export)</source>
        <translation>Inclure le &amp;nom du patient (export identifié)</translation>
    </message>
    <message>
        <source>S&amp;igned by:</source>
        <translation>S&amp;igné par :</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::FirstRunDialog</name>
    <message>
        <source>Welcome to EgoReach</source>
        <translation>Bienvenue dans EgoReach</translation>
    </message>
    <message>
        <source>There is no clinical database yet. It will be created at:</source>
        <translation>Il n’y a pas encore de base clinique. Elle sera créée ici :</translation>
    </message>
    <message>
        <source>A new clinic with its first administrator</source>
        <translation>Une nouvelle clinique avec son premier administrateur</translation>
    </message>
    <message>
        <source>&amp;User name:</source>
        <translation>&amp;Nom d’utilisateur :</translation>
    </message>
    <message>
        <source>&amp;Password:</source>
        <translation>&amp;Mot de passe :</translation>
    </message>
    <message>
        <source>&amp;Repeat the password:</source>
        <translation>&amp;Répétez le mot de passe :</translation>
    </message>
    <message>
        <source>&amp;Create the clinic</source>
        <translation>&amp;Créer la clinique</translation>
    </message>
    <message>
        <source>Or try the product first</source>
        <translation>Ou essayez d’abord le produit</translation>
    </message>
    <message>
        <source>The demonstration clinic has patients with simulated sessions.</source>
        <translation>La clinique de démonstration a des patients avec des séances simulées.</translation>
    </message>
    <message>
        <source>Open the &amp;demonstration clinic</source>
        <translation>Ouvrir la clinique de &amp;démonstration</translation>
    </message>
    <message>
        <source>Demonstration clinic</source>
        <translation>Clinique de démonstration</translation>
    </message>
    <message>
        <source>Sign in with one of these accounts:
%1</source>
        <translation>Connectez-vous avec l’un de ces comptes :
%1</translation>
    </message>
    <message>
        <source>Enter a user name.</source>
        <translation>Saisissez un nom d’utilisateur.</translation>
    </message>
    <message>
        <source>The password needs at least %1 characters.</source>
        <translation>Le mot de passe doit avoir au moins %1 caractères.</translation>
    </message>
    <message>
        <source>The two passwords differ.</source>
        <translation>Les deux mots de passe diffèrent.</translation>
    </message>
    <message>
        <source>Building the demonstration clinic…</source>
        <translation>Création de la clinique de démonstration…</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::GameProcess</name>
    <message>
        <source>The game could not be started (%1).</source>
        <translation>Le jeu n’a pas pu démarrer (%1).</translation>
    </message>
    <message>
        <source>The game stopped unexpectedly (crashed or was killed).</source>
        <translation>Le jeu s’est arrêté de façon inattendue (plantage ou arrêt forcé).</translation>
    </message>
    <message>
        <source>The game ended with an error (exit status %1): %2</source>
        <translation>Le jeu s’est terminé sur une erreur (code de sortie %1) : %2</translation>
    </message>
    <message>
        <source>no message</source>
        <translation>aucun message</translation>
    </message>
    <message>
        <source>The session was stopped early; its committed trials are kept.</source>
        <translation>La séance a été arrêtée avant la fin ; ses essais enregistrés sont conservés.</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::InstrumentForm</name>
    <message>
        <source>Official wording of the instrument.</source>
        <translation>Formulation officielle de l’instrument.</translation>
    </message>
    <message>
        <source>Item texts in our own words, not the authors&apos; wording.</source>
        <translation>Textes des items dans nos propres mots, pas la formulation des auteurs.</translation>
    </message>
    <message>
        <source>Unconfirmed in the published sources, the scores depend on it:</source>
        <translation>Non confirmé par les sources publiées, les scores en dépendent :</translation>
    </message>
    <message>
        <source>Scores</source>
        <translation>Scores</translation>
    </message>
    <message>
        <source>unconfirmed, see the note above</source>
        <translation>non confirmé, voir la note ci-dessus</translation>
    </message>
    <message>
        <source>No answer: every item needs one.</source>
        <translation>Pas de réponse : chaque item en demande une.</translation>
    </message>
    <message>
        <source>Some items have no answer.</source>
        <translation>Certains items n’ont pas de réponse.</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::ItemInput</name>
    <message>
        <source>not entered</source>
        <translation>non saisi</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::KioskPage</name>
    <message>
        <source>Hello! Today&apos;s exercises</source>
        <translation>Bonjour ! Les exercices du jour</translation>
    </message>
    <message>
        <source>Nothing is prescribed for today. Please ask your therapist.</source>
        <translation>Rien n’est prescrit aujourd’hui. Demandez à votre thérapeute.</translation>
    </message>
    <message>
        <source>Start: %1</source>
        <translation>Commencer : %1</translation>
    </message>
    <message>
        <source>Well done, the session is over.</source>
        <translation>Bravo, la séance est terminée.</translation>
    </message>
    <message>
        <source>The session is running…</source>
        <translation>La séance est en cours…</translation>
    </message>
    <message>
        <source>The questionnaire is not available.</source>
        <translation>Le questionnaire n’est pas disponible.</translation>
    </message>
    <message>
        <source>Thank you, your answers are saved.</source>
        <translation>Merci, vos réponses sont enregistrées.</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::KioskQuestionnaire</name>
    <message>
        <source>Thank you! Send your answers?</source>
        <translation>Merci ! Envoyer vos réponses ?</translation>
    </message>
    <message>
        <source>You can go back to change an answer.</source>
        <translation>Vous pouvez revenir en arrière pour changer une réponse.</translation>
    </message>
    <message>
        <source>Back</source>
        <translation>Retour</translation>
    </message>
    <message>
        <source>Next</source>
        <translation>Suivant</translation>
    </message>
    <message>
        <source>Send my answers</source>
        <translation>Envoyer mes réponses</translation>
    </message>
    <message>
        <source>Question %1 of %2</source>
        <translation>Question %1 sur %2</translation>
    </message>
    <message>
        <source>Please choose an answer.</source>
        <translation>Veuillez choisir une réponse.</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::LockPage</name>
    <message>
        <source>The screen is locked</source>
        <translation>L’écran est verrouillé</translation>
    </message>
    <message>
        <source>Password</source>
        <translation>Mot de passe</translation>
    </message>
    <message>
        <source>&amp;Password:</source>
        <translation>&amp;Mot de passe :</translation>
    </message>
    <message>
        <source>&amp;Unlock</source>
        <translation>&amp;Déverrouiller</translation>
    </message>
    <message>
        <source>S&amp;witch user</source>
        <translation>C&amp;hanger d’utilisateur</translation>
    </message>
    <message>
        <source>Signed in: %1</source>
        <translation>Connecté : %1</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::LoginDialog</name>
    <message>
        <source>This account is locked after too many wrong passwords. Try again later or ask an administrator to unlock it.</source>
        <translation>Ce compte est verrouillé après trop de mots de passe erronés. Réessayez plus tard ou demandez à un administrateur de le déverrouiller.</translation>
    </message>
    <message>
        <source>Wrong user name or password.</source>
        <translation>Nom d’utilisateur ou mot de passe erroné.</translation>
    </message>
    <message>
        <source>EgoReach — sign in</source>
        <translation>EgoReach — connexion</translation>
    </message>
    <message>
        <source>Sign in with your EgoReach account.</source>
        <translation>Connectez-vous avec votre compte EgoReach.</translation>
    </message>
    <message>
        <source>User name</source>
        <translation>Nom d’utilisateur</translation>
    </message>
    <message>
        <source>Password</source>
        <translation>Mot de passe</translation>
    </message>
    <message>
        <source>&amp;User name:</source>
        <translation>&amp;Nom d’utilisateur :</translation>
    </message>
    <message>
        <source>&amp;Password:</source>
        <translation>&amp;Mot de passe :</translation>
    </message>
    <message>
        <source>&amp;Sign in</source>
        <translation>&amp;Se connecter</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Quitter</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::MainWindow</name>
    <message>
        <source>EgoReach dashboard</source>
        <translation>Tableau de bord EgoReach</translation>
    </message>
    <message>
        <source>Signed in as %1 (%2)</source>
        <translation>Connecté en tant que %1 (%2)</translation>
    </message>
    <message>
        <source>&amp;Dashboard</source>
        <translation>&amp;Tableau de bord</translation>
    </message>
    <message>
        <source>&amp;Lock the screen</source>
        <translation>&amp;Verrouiller l’écran</translation>
    </message>
    <message>
        <source>&amp;Sign out</source>
        <translation>Se &amp;déconnecter</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Quitter</translation>
    </message>
    <message>
        <source>&amp;Patients</source>
        <translation>&amp;Patients</translation>
    </message>
    <message>
        <source>Patient &amp;list</source>
        <translation>&amp;Liste des patients</translation>
    </message>
    <message>
        <source>&amp;New patient…</source>
        <translation>&amp;Nouveau patient…</translation>
    </message>
    <message>
        <source>&amp;Overview</source>
        <translation>&amp;Vue d’ensemble</translation>
    </message>
    <message>
        <source>P&amp;rogram</source>
        <translation>P&amp;rogramme</translation>
    </message>
    <message>
        <source>Pro&amp;gress</source>
        <translation>Pro&amp;grès</translation>
    </message>
    <message>
        <source>&amp;Questionnaires and scales</source>
        <translation>&amp;Questionnaires et échelles</translation>
    </message>
    <message>
        <source>&amp;Administration</source>
        <translation>&amp;Administration</translation>
    </message>
    <message>
        <source>&amp;Accounts, audit log and database</source>
        <translation>&amp;Comptes, journal d’audit et base</translation>
    </message>
    <message>
        <source>&amp;Settings</source>
        <translation>&amp;Réglages</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Langue</translation>
    </message>
    <message>
        <source>The system&apos;s language</source>
        <translation>La langue du système</translation>
    </message>
    <message>
        <source>&amp;Idle time before locking…</source>
        <translation>&amp;Délai d’inactivité avant verrouillage…</translation>
    </message>
    <message>
        <source>Screen lock</source>
        <translation>Verrouillage de l’écran</translation>
    </message>
    <message>
        <source>Lock the screen after this many idle minutes (0: never):</source>
        <translation>Verrouiller l’écran après ce nombre de minutes d’inactivité (0 : jamais) :</translation>
    </message>
    <message>
        <source>&amp;Calibration</source>
        <translation>&amp;Calibration</translation>
    </message>
    <message>
        <source>Restored from %1. The replaced database is kept as %2.</source>
        <translation>Restauré depuis %1. La base remplacée est conservée dans %2.</translation>
    </message>
    <message>
        <source>(nothing to keep)</source>
        <translation>(rien à conserver)</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::PatientForm</name>
    <message>
        <source>Edit patient</source>
        <translation>Modifier le patient</translation>
    </message>
    <message>
        <source>New patient</source>
        <translation>Nouveau patient</translation>
    </message>
    <message>
        <source>optional; identifying, shown only when asked for</source>
        <translation>facultatif ; identifiant, affiché seulement sur demande</translation>
    </message>
    <message>
        <source>optional, e.g. 1956</source>
        <translation>facultatif, p. ex. 1956</translation>
    </message>
    <message>
        <source>optional, metres, e.g. 1.72</source>
        <translation>facultatif, en mètres, p. ex. 1,72</translation>
    </message>
    <message>
        <source>&amp;Pseudonym:</source>
        <translation>&amp;Pseudonyme :</translation>
    </message>
    <message>
        <source>Full &amp;name:</source>
        <translation>&amp;Nom complet :</translation>
    </message>
    <message>
        <source>&amp;Year of birth:</source>
        <translation>&amp;Année de naissance :</translation>
    </message>
    <message>
        <source>Se&amp;x:</source>
        <translation>Se&amp;xe :</translation>
    </message>
    <message>
        <source>&amp;Handedness:</source>
        <translation>&amp;Latéralité :</translation>
    </message>
    <message>
        <source>&amp;Affected side:</source>
        <translation>Côté &amp;atteint :</translation>
    </message>
    <message>
        <source>H&amp;eight (m):</source>
        <translation>&amp;Taille (m) :</translation>
    </message>
    <message>
        <source>N&amp;otes:</source>
        <translation>N&amp;otes :</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Enregistrer</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <source>Enter a pseudonym.</source>
        <translation>Saisissez un pseudonyme.</translation>
    </message>
    <message>
        <source>Enter a year between %1 and %2.</source>
        <translation>Saisissez une année entre %1 et %2.</translation>
    </message>
    <message>
        <source>Another patient already has this pseudonym.</source>
        <translation>Un autre patient a déjà ce pseudonyme.</translation>
    </message>
    <message>
        <source>A pseudonym has at most %1 characters (an accented letter counts as two).</source>
        <translation>Un pseudonyme a au plus %1 caractères (une lettre accentuée compte pour deux).</translation>
    </message>
    <message>
        <source>Enter the standing height in metres, more than %1 and less than %2.</source>
        <translation>Saisissez la taille debout en mètres, plus de %1 et moins de %2.</translation>
    </message>
    <message>
        <source>Default body of the height</source>
        <translation>Corps par défaut de la taille</translation>
    </message>
    <message>
        <source>Measured with a tape</source>
        <translation>Mesuré au mètre ruban</translation>
    </message>
    <message>
        <source>Read from a calibration recording</source>
        <translation>Lu dans un enregistrement de calibration</translation>
    </message>
    <message>
        <source>metres, shoulder joint to shoulder joint</source>
        <translation>mètres, d’articulation d’épaule à articulation d’épaule</translation>
    </message>
    <message>
        <source>metres, shoulder joint to elbow</source>
        <translation>mètres, de l’épaule au coude</translation>
    </message>
    <message>
        <source>metres, elbow to wrist</source>
        <translation>mètres, du coude au poignet</translation>
    </message>
    <message>
        <source>&amp;Read a recording…</source>
        <translation>&amp;Lire un enregistrement…</translation>
    </message>
    <message>
        <source>&amp;Body:</source>
        <translation>&amp;Corps :</translation>
    </message>
    <message>
        <source>Calibration recording:</source>
        <translation>Enregistrement de calibration :</translation>
    </message>
    <message>
        <source>Shoulder &amp;width (m):</source>
        <translation>&amp;Largeur d’épaules (m) :</translation>
    </message>
    <message>
        <source>&amp;Upper arm (m):</source>
        <translation>&amp;Bras (m) :</translation>
    </message>
    <message>
        <source>&amp;Forearm (m):</source>
        <translation>&amp;Avant-bras (m) :</translation>
    </message>
    <message>
        <source>Calibration recording</source>
        <translation>Enregistrement de calibration</translation>
    </message>
    <message>
        <source>BVH recordings (*.bvh)</source>
        <translation>Enregistrements BVH (*.bvh)</translation>
    </message>
    <message>
        <source>No recording read yet.</source>
        <translation>Aucun enregistrement lu pour l’instant.</translation>
    </message>
    <message>
        <source>This recording cannot give the body: %1</source>
        <translation>Cet enregistrement ne peut pas donner le corps : %1</translation>
    </message>
    <message>
        <source>Read the patient&apos;s calibration recording, or choose another body.</source>
        <translation>Lisez l’enregistrement de calibration du patient, ou choisissez un autre corps.</translation>
    </message>
    <message>
        <source>A measured body needs the standing height.</source>
        <translation>Un corps mesuré a besoin de la taille debout.</translation>
    </message>
    <message>
        <source>Enter the length in metres, more than %1 and less than %2.</source>
        <translation>Saisissez la longueur en mètres, plus de %1 et moins de %2.</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::PatientListModel</name>
    <message>
        <source>never</source>
        <translation>jamais</translation>
    </message>
    <message>
        <source>Pseudonym</source>
        <translation>Pseudonyme</translation>
    </message>
    <message>
        <source>Affected side</source>
        <translation>Côté atteint</translation>
    </message>
    <message>
        <source>Sessions</source>
        <translation>Séances</translation>
    </message>
    <message>
        <source>Last session</source>
        <translation>Dernière séance</translation>
    </message>
    <message>
        <source>%1 (archived)</source>
        <translation>%1 (archivé)</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::PatientListPage</name>
    <message>
        <source>&amp;Search:</source>
        <translation>&amp;Rechercher :</translation>
    </message>
    <message>
        <source>Pseudonym</source>
        <translation>Pseudonyme</translation>
    </message>
    <message>
        <source>Search patients by pseudonym</source>
        <translation>Rechercher des patients par pseudonyme</translation>
    </message>
    <message>
        <source>&amp;New patient…</source>
        <translation>&amp;Nouveau patient…</translation>
    </message>
    <message>
        <source>&amp;Open</source>
        <translation>&amp;Ouvrir</translation>
    </message>
    <message>
        <source>Patients</source>
        <translation>Patients</translation>
    </message>
    <message>
        <source>Which patients to list</source>
        <translation>Quels patients lister</translation>
    </message>
    <message>
        <source>Patients in care</source>
        <translation>Patients suivis</translation>
    </message>
    <message>
        <source>Archived patients</source>
        <translation>Patients archivés</translation>
    </message>
    <message>
        <source>All patients</source>
        <translation>Tous les patients</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::PatientPage</name>
    <message>
        <source>&amp;Edit…</source>
        <translation>&amp;Modifier…</translation>
    </message>
    <message>
        <source>P&amp;rogram…</source>
        <translation>P&amp;rogramme…</translation>
    </message>
    <message>
        <source>Pro&amp;gress</source>
        <translation>Pro&amp;grès</translation>
    </message>
    <message>
        <source>Active program</source>
        <translation>Programme actif</translation>
    </message>
    <message>
        <source>Detection threshold (JND)</source>
        <translation>Seuil de détection (JND)</translation>
    </message>
    <message>
        <source>Next session&apos;s gain</source>
        <translation>Gain de la prochaine séance</translation>
    </message>
    <message>
        <source>Last sessions</source>
        <translation>Dernières séances</translation>
    </message>
    <message>
        <source>born %1</source>
        <translation>né(e) en %1</translation>
    </message>
    <message>
        <source>affected side: %1</source>
        <translation>côté atteint : %1</translation>
    </message>
    <message>
        <source>height %1 m</source>
        <translation>taille %1 m</translation>
    </message>
    <message>
        <source>%1
Games: %2
%3 sessions a week, %4 trials each
Policy: %5
Safety limits: %6 to %7</source>
        <translation>%1
Jeux : %2
%3 séances par semaine, %4 essais chacune
Politique : %5
Limites de sécurité : %6 à %7</translation>
    </message>
    <message>
        <source>No program prescribed.</source>
        <translation>Aucun programme prescrit.</translation>
    </message>
    <message>
        <source>below %1 (noticed at every level presented)</source>
        <translation>sous %1 (remarqué à chaque niveau présenté)</translation>
    </message>
    <message>
        <source>above %1 (unnoticed at every level presented)</source>
        <translation>au-dessus de %1 (non remarqué à chaque niveau présenté)</translation>
    </message>
    <message>
        <source>Amplification: %1
Hindrance: not measured
Calibrated %2</source>
        <translation>Amplification : %1
Freinage : non mesuré
Calibré le %2</translation>
    </message>
    <message>
        <source>Not calibrated yet.</source>
        <translation>Pas encore calibré.</translation>
    </message>
    <message>
        <source>Unknown</source>
        <translation>Inconnu</translation>
    </message>
    <message>
        <source>No gain can be chosen yet</source>
        <translation>Aucun gain ne peut encore être choisi</translation>
    </message>
    <message>
        <source>Started</source>
        <translation>Début</translation>
    </message>
    <message>
        <source>Game</source>
        <translation>Jeu</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>État</translation>
    </message>
    <message>
        <source>Trials</source>
        <translation>Essais</translation>
    </message>
    <message>
        <source>Success</source>
        <translation>Réussite</translation>
    </message>
    <message>
        <source>Mean gain</source>
        <translation>Gain moyen</translation>
    </message>
    <message>
        <source>80 % of the amplification JND (%1) gives %2.</source>
        <translation>80 % du JND d’amplification (%1) donne %2.</translation>
    </message>
    <message>
        <source>Performance-based: the first session starts at %1.</source>
        <translation>Selon la performance : la première séance commence à %1.</translation>
    </message>
    <message>
        <source>Performance-based: after %1 successes in %2 trials at %3, the policy proposes %4.</source>
        <translation>Selon la performance : après %1 réussites en %2 essais à %3, la politique propose %4.</translation>
    </message>
    <message>
        <source>The program&apos;s fixed gain: %1.</source>
        <translation>Le gain fixe du programme : %1.</translation>
    </message>
    <message>
        <source>The safety limits (%1 to %2, at most %3 of change from the last session) bring it to %4.</source>
        <translation>Les limites de sécurité (%1 à %2, au plus %3 de changement depuis la dernière séance) le ramènent à %4.</translation>
    </message>
    <message>
        <source>&amp;Calibration…</source>
        <translation>&amp;Calibration…</translation>
    </message>
    <message>
        <source>Session</source>
        <translation>Séance</translation>
    </message>
    <message>
        <source>Game of the session</source>
        <translation>Jeu de la séance</translation>
    </message>
    <message>
        <source>Where the session is played</source>
        <translation>Où la séance est jouée</translation>
    </message>
    <message>
        <source>&amp;Start the session</source>
        <translation>&amp;Démarrer la séance</translation>
    </message>
    <message>
        <source>Archive %1? The record is kept and exported, but the patient leaves the list and gets no new program or session until restored.</source>
        <translation>Archiver %1 ? Le dossier est conservé et exporté, mais le patient quitte la liste et n’a plus de nouveau programme ni de nouvelle séance jusqu’à sa restauration.</translation>
    </message>
    <message>
        <source>Restore %1 to the patients in care?</source>
        <translation>Remettre %1 parmi les patients suivis ?</translation>
    </message>
    <message>
        <source>Archive the patient</source>
        <translation>Archiver le patient</translation>
    </message>
    <message>
        <source>Restore the patient</source>
        <translation>Restaurer le patient</translation>
    </message>
    <message>
        <source>Res&amp;tore</source>
        <translation>Res&amp;taurer</translation>
    </message>
    <message>
        <source>&amp;Archive…</source>
        <translation>&amp;Archiver…</translation>
    </message>
    <message>
        <source>Archived on %1: no new program or session until restored.</source>
        <translation>Archivé le %1 : aucun nouveau programme ni séance jusqu’à sa restauration.</translation>
    </message>
    <message>
        <source>measured with a tape</source>
        <translation>mesuré au mètre ruban</translation>
    </message>
    <message>
        <source>read from the calibration recording %1</source>
        <translation>lu dans l’enregistrement de calibration %1</translation>
    </message>
    <message>
        <source>Body in the games: %1 (height %2 m, shoulder width %3 m, upper arm %4 m, forearm %5 m).</source>
        <translation>Corps dans les jeux : %1 (taille %2 m, largeur d’épaules %3 m, bras %4 m, avant-bras %5 m).</translation>
    </message>
    <message>
        <source>Body in the games: the default body of a %1 m height (not measured).</source>
        <translation>Corps dans les jeux : le corps par défaut d’une taille de %1 m (non mesuré).</translation>
    </message>
    <message>
        <source>Body in the games: the default body of a %1 m height (neither height nor body measured).</source>
        <translation>Corps dans les jeux : le corps par défaut d’une taille de %1 m (ni taille ni corps mesurés).</translation>
    </message>
    <message>
        <source>Distortion: %1</source>
        <translation>Distorsion : %1</translation>
    </message>
    <message>
        <source>Distortion: %1, strength %2, action range %3 m</source>
        <translation>Distorsion : %1, force %2, portée d’action %3 m</translation>
    </message>
    <message>
        <source>&amp;Questionnaires and scales…</source>
        <translation>&amp;Questionnaires et échelles…</translation>
    </message>
    <message>
        <source>E&amp;xport…</source>
        <translation>E&amp;xporter…</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::ProgramPage</name>
    <message>
        <source>&amp;Name:</source>
        <translation>&amp;Nom :</translation>
    </message>
    <message>
        <source>&amp;Games:</source>
        <translation>&amp;Jeux :</translation>
    </message>
    <message>
        <source>Sessions a &amp;week:</source>
        <translation>Séances par &amp;semaine :</translation>
    </message>
    <message>
        <source>&amp;Trials a session:</source>
        <translation>&amp;Essais par séance :</translation>
    </message>
    <message>
        <source>Gain &amp;policy:</source>
        <translation>&amp;Politique de gain :</translation>
    </message>
    <message>
        <source>Ga&amp;in (fixed, or the first session):</source>
        <translation>Ga&amp;in (fixe, ou de la première séance) :</translation>
    </message>
    <message>
        <source>&amp;Lowest gain (hindrance limit):</source>
        <translation>Gain le plus &amp;bas (limite de freinage) :</translation>
    </message>
    <message>
        <source>&amp;Highest gain (amplification limit):</source>
        <translation>Gain le plus &amp;haut (limite d’amplification) :</translation>
    </message>
    <message>
        <source>&amp;Save the program</source>
        <translation>&amp;Enregistrer le programme</translation>
    </message>
    <message>
        <source>Program of %1</source>
        <translation>Programme de %1</translation>
    </message>
    <message>
        <source>Reaching program</source>
        <translation>Programme d’atteinte</translation>
    </message>
    <message>
        <source>Saved: this is now the patient&apos;s active program.</source>
        <translation>Enregistré : c’est maintenant le programme actif du patient.</translation>
    </message>
    <message>
        <source>&amp;Distortion:</source>
        <translation>&amp;Distorsion :</translation>
    </message>
    <message>
        <source>&amp;Strength (exponential: no unit; cosine: m):</source>
        <translation>&amp;Force (exponentielle : sans unité ; cosinus : m) :</translation>
    </message>
    <message>
        <source>&amp;Action range:</source>
        <translation>Portée d’&amp;action :</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::ProgressPage</name>
    <message>
        <source>Gain and detection threshold</source>
        <translation>Gain et seuil de détection</translation>
    </message>
    <message>
        <source>Success rate</source>
        <translation>Taux de réussite</translation>
    </message>
    <message>
        <source>Movement time</source>
        <translation>Durée du mouvement</translation>
    </message>
    <message>
        <source>Peak speed</source>
        <translation>Vitesse maximale</translation>
    </message>
    <message>
        <source>Smoothness (SPARC)</source>
        <translation>Fluidité (SPARC)</translation>
    </message>
    <message>
        <source>Path length ratio</source>
        <translation>Rapport de longueur de trajet</translation>
    </message>
    <message>
        <source>Progress of %1</source>
        <translation>Progrès de %1</translation>
    </message>
    <message>
        <source>Gain (dB)</source>
        <translation>Gain (dB)</translation>
    </message>
    <message>
        <source>JND (dB)</source>
        <translation>JND (dB)</translation>
    </message>
    <message>
        <source>Success (%)</source>
        <translation>Réussite (%)</translation>
    </message>
    <message>
        <source>Movement time (s)</source>
        <translation>Durée du mouvement (s)</translation>
    </message>
    <message>
        <source>Peak speed (m/s)</source>
        <translation>Vitesse maximale (m/s)</translation>
    </message>
    <message>
        <source>SPARC</source>
        <translation>SPARC</translation>
    </message>
    <message>
        <source>Sessions</source>
        <translation>Séances</translation>
    </message>
    <message>
        <source>Questionnaires and scales</source>
        <translation>Questionnaires et échelles</translation>
    </message>
    <message>
        <source>credited</source>
        <translation>crédité</translation>
    </message>
    <message>
        <source>No questionnaire or clinical scale is recorded yet.</source>
        <translation>Aucun questionnaire ni échelle clinique n’est encore enregistré.</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::QuestionnairesPage</name>
    <message>
        <source>Instrument</source>
        <translation>Instrument</translation>
    </message>
    <message>
        <source>&amp;Enter…</source>
        <translation>&amp;Saisir…</translation>
    </message>
    <message>
        <source>&amp;Instrument:</source>
        <translation>&amp;Instrument :</translation>
    </message>
    <message>
        <source>Date</source>
        <translation>Date</translation>
    </message>
    <message>
        <source>Side</source>
        <translation>Côté</translation>
    </message>
    <message>
        <source>Scores</source>
        <translation>Scores</translation>
    </message>
    <message>
        <source>Recorded questionnaires and scales</source>
        <translation>Questionnaires et échelles enregistrés</translation>
    </message>
    <message>
        <source>&amp;Date:</source>
        <translation>&amp;Date :</translation>
    </message>
    <message>
        <source>Side tested</source>
        <translation>Côté testé</translation>
    </message>
    <message>
        <source>Assessor:</source>
        <translation>Évaluateur :</translation>
    </message>
    <message>
        <source>&amp;Cancel</source>
        <translation>&amp;Annuler</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Enregistrer</translation>
    </message>
    <message>
        <source>Questionnaires and scales of %1</source>
        <translation>Questionnaires et échelles de %1</translation>
    </message>
    <message>
        <source>Side &amp;tested:</source>
        <translation>Côté &amp;testé :</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::ScoreNames</name>
    <message>
        <source>Total</source>
        <translation>Total</translation>
    </message>
    <message>
        <source>Ownership</source>
        <translation>Appropriation</translation>
    </message>
    <message>
        <source>Agency</source>
        <translation>Agentivité</translation>
    </message>
    <message>
        <source>Change</source>
        <translation>Changement</translation>
    </message>
    <message>
        <source>Appearance</source>
        <translation>Apparence</translation>
    </message>
    <message>
        <source>Response</source>
        <translation>Réponse</translation>
    </message>
    <message>
        <source>Multi-sensory</source>
        <translation>Multisensoriel</translation>
    </message>
    <message>
        <source>Embodiment</source>
        <translation>Incarnation</translation>
    </message>
    <message>
        <source>Interest/enjoyment</source>
        <translation>Intérêt/plaisir</translation>
    </message>
    <message>
        <source>Perceived competence</source>
        <translation>Compétence perçue</translation>
    </message>
    <message>
        <source>Effort/importance</source>
        <translation>Effort/importance</translation>
    </message>
    <message>
        <source>Pressure/tension</source>
        <translation>Pression/tension</translation>
    </message>
    <message>
        <source>A. Shoulder, elbow, forearm</source>
        <translation>A. Épaule, coude, avant-bras</translation>
    </message>
    <message>
        <source>B. Wrist</source>
        <translation>B. Poignet</translation>
    </message>
    <message>
        <source>C. Hand</source>
        <translation>C. Main</translation>
    </message>
    <message>
        <source>D. Coordination, speed</source>
        <translation>D. Coordination, vitesse</translation>
    </message>
    <message>
        <source>Grasp</source>
        <translation>Saisie</translation>
    </message>
    <message>
        <source>Grip</source>
        <translation>Prise</translation>
    </message>
    <message>
        <source>Pinch</source>
        <translation>Pince</translation>
    </message>
    <message>
        <source>Gross movement</source>
        <translation>Mouvement global</translation>
    </message>
    <message>
        <source>Left hand</source>
        <translation>Main gauche</translation>
    </message>
    <message>
        <source>Right hand</source>
        <translation>Main droite</translation>
    </message>
    <message>
        <source>Detected</source>
        <translation>Détecté</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::SessionMonitor</name>
    <message>
        <source>Headset (the system&apos;s OpenXR runtime)</source>
        <translation>Casque (le runtime OpenXR du système)</translation>
    </message>
    <message>
        <source>Desktop window</source>
        <translation>Fenêtre de bureau</translation>
    </message>
    <message>
        <source>Simulated patient (demonstration)</source>
        <translation>Patient simulé (démonstration)</translation>
    </message>
    <message>
        <source>No session running.</source>
        <translation>Aucune séance en cours.</translation>
    </message>
    <message>
        <source>S&amp;top the session</source>
        <translation>&amp;Arrêter la séance</translation>
    </message>
    <message>
        <source>Trials of the running session</source>
        <translation>Essais de la séance en cours</translation>
    </message>
    <message>
        <source>The session could not be planned: %1</source>
        <translation>La séance n’a pas pu être planifiée : %1</translation>
    </message>
    <message>
        <source>Session %1: %2</source>
        <translation>Séance %1 : %2</translation>
    </message>
    <message>
        <source>Gain in force: %1 (%2)</source>
        <translation>Gain appliqué : %1 (%2)</translation>
    </message>
    <message>
        <source>set by the procedure, trial by trial</source>
        <translation>fixé par la procédure, essai par essai</translation>
    </message>
    <message>
        <source>Starting the game…</source>
        <translation>Démarrage du jeu…</translation>
    </message>
    <message>
        <source>Stopping: the trial under way is dropped, the committed ones kept…</source>
        <translation>Arrêt : l’essai en cours est abandonné, les essais enregistrés sont conservés…</translation>
    </message>
    <message>
        <source>Running.</source>
        <translation>En cours.</translation>
    </message>
    <message>
        <source>Current target: %1, trial %2</source>
        <translation>Cible actuelle : %1, essai %2</translation>
    </message>
    <message>
        <source>Gain in force: %1</source>
        <translation>Gain appliqué : %1</translation>
    </message>
    <message>
        <source>Trials done: %1 of %2; success: %3</source>
        <translation>Essais faits : %1 sur %2 ; réussite : %3</translation>
    </message>
    <message>
        <source>none yet</source>
        <translation>aucun pour l’instant</translation>
    </message>
    <message>
        <source>Session %1.</source>
        <translation>Séance %1.</translation>
    </message>
    <message>
        <source>Session %1. %2</source>
        <translation>Séance %1. %2</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::SessionPage</name>
    <message>
        <source>Trials of the session</source>
        <translation>Essais de la séance</translation>
    </message>
    <message>
        <source>Hand paths of the selected trial</source>
        <translation>Trajets de la main de l’essai choisi</translation>
    </message>
    <message>
        <source>Session of %1 — %2, %3</source>
        <translation>Séance du %1 — %2, %3</translation>
    </message>
    <message>
        <source>No trial selected</source>
        <translation>Aucun essai choisi</translation>
    </message>
    <message>
        <source>Hand paths of trial %1 (side view)</source>
        <translation>Trajets de la main de l’essai %1 (vue de côté)</translation>
    </message>
    <message>
        <source>Real hand</source>
        <translation>Main réelle</translation>
    </message>
    <message>
        <source>Displayed hand</source>
        <translation>Main affichée</translation>
    </message>
    <message>
        <source>Horizontal distance from the start (m)</source>
        <translation>Distance horizontale depuis le départ (m)</translation>
    </message>
    <message>
        <source>Height (m)</source>
        <translation>Hauteur (m)</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::TrialTableModel</name>
    <message>
        <source>reached</source>
        <translation>atteinte</translation>
    </message>
    <message>
        <source>missed</source>
        <translation>manquée</translation>
    </message>
    <message>
        <source>noticed</source>
        <translation>remarquée</translation>
    </message>
    <message>
        <source>unnoticed</source>
        <translation>non remarquée</translation>
    </message>
    <message>
        <source>Trial</source>
        <translation>Essai</translation>
    </message>
    <message>
        <source>Outcome</source>
        <translation>Résultat</translation>
    </message>
    <message>
        <source>Gain</source>
        <translation>Gain</translation>
    </message>
    <message>
        <source>Movement time (s)</source>
        <translation>Durée du mouvement (s)</translation>
    </message>
    <message>
        <source>Peak speed (m/s)</source>
        <translation>Vitesse maximale (m/s)</translation>
    </message>
    <message>
        <source>Path length ratio</source>
        <translation>Rapport de longueur de trajet</translation>
    </message>
    <message>
        <source>SPARC</source>
        <translation>SPARC</translation>
    </message>
    <message>
        <source>Distortion</source>
        <translation>Distorsion</translation>
    </message>
</context>
</TS>
