<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>ProgressReport</name>
    <message>
        <source>%1 dB</source>
        <translation>%1 dB</translation>
    </message>
    <message>
        <source>below %1</source>
        <translation>unter %1</translation>
    </message>
    <message>
        <source>above %1</source>
        <translation>über %1</translation>
    </message>
    <message>
        <source>%1 ± %2 dB</source>
        <translation>%1 ± %2 dB</translation>
    </message>
    <message>
        <source>Progress report of %1</source>
        <translation>Verlaufsbericht von %1</translation>
    </message>
    <message>
        <source>EgoReach %1 – progress report</source>
        <translation>EgoReach %1 – Verlaufsbericht</translation>
    </message>
    <message>
        <source>Generated %1</source>
        <translation>Erstellt am %1</translation>
    </message>
    <message>
        <source>Page %1 of %2</source>
        <translation>Seite %1 von %2</translation>
    </message>
    <message>
        <source>Identified: contains the patient&apos;s name</source>
        <translation>Identifiziert: enthält den Namen des Patienten</translation>
    </message>
    <message>
        <source>Pseudonymised</source>
        <translation>Pseudonymisiert</translation>
    </message>
    <message>
        <source>Patient %1</source>
        <translation>Patient %1</translation>
    </message>
    <message>
        <source>Period %1 to %2</source>
        <translation>Zeitraum %1 bis %2</translation>
    </message>
    <message>
        <source>Progress report</source>
        <translation>Verlaufsbericht</translation>
    </message>
    <message>
        <source>Patient: %1</source>
        <translation>Patient: %1</translation>
    </message>
    <message>
        <source>Name: %1</source>
        <translation>Name: %1</translation>
    </message>
    <message>
        <source>Birth year: %1</source>
        <translation>Geburtsjahr: %1</translation>
    </message>
    <message>
        <source>Affected side: %1</source>
        <translation>Betroffene Seite: %1</translation>
    </message>
    <message>
        <source>Reporting period: %1 to %2</source>
        <translation>Berichtszeitraum: %1 bis %2</translation>
    </message>
    <message>
        <source>Sessions in the period: %1</source>
        <translation>Sitzungen im Zeitraum: %1</translation>
    </message>
    <message>
        <source>Prescription and gain policy</source>
        <translation>Verordnung und Verstärkungsregel</translation>
    </message>
    <message>
        <source>No program was prescribed during the period.</source>
        <translation>Im Zeitraum war kein Programm verordnet.</translation>
    </message>
    <message>
        <source>%1 (from %2%3)</source>
        <translation>%1 (seit %2%3)</translation>
    </message>
    <message>
        <source>, active</source>
        <translation>, aktiv</translation>
    </message>
    <message>
        <source>, ended</source>
        <translation>, beendet</translation>
    </message>
    <message>
        <source>Games: %1; %2 sessions per week, %3 trials per session.</source>
        <translation>Spiele: %1; %2 Sitzungen pro Woche, %3 Versuche pro Sitzung.</translation>
    </message>
    <message>
        <source>Gain policy: %1, starting at %2; limits %3 to %4 (the games never leave them).</source>
        <translation>Verstärkungsregel: %1, Beginn bei %2; Grenzen %3 bis %4 (die Spiele verlassen sie nie).</translation>
    </message>
    <message>
        <source>Distortion: %1.</source>
        <translation>Verzerrung: %1.</translation>
    </message>
    <message>
        <source>Sessions</source>
        <translation>Sitzungen</translation>
    </message>
    <message>
        <source>No session in the period.</source>
        <translation>Keine Sitzung im Zeitraum.</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <source>#</source>
        <translation>Nr.</translation>
    </message>
    <message>
        <source>Date</source>
        <translation>Datum</translation>
    </message>
    <message>
        <source>Game</source>
        <translation>Spiel</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <source>Trials</source>
        <translation>Versuche</translation>
    </message>
    <message>
        <source>Success</source>
        <translation>Erfolg</translation>
    </message>
    <message>
        <source>Gain</source>
        <translation>Verstärkung</translation>
    </message>
    <message>
        <source>Movement time (s)</source>
        <translation>Bewegungszeit (s)</translation>
    </message>
    <message>
        <source>SPARC</source>
        <translation>SPARC</translation>
    </message>
    <message>
        <source>Detection threshold (JND) of each sign</source>
        <translation>Wahrnehmungsschwelle (JND) jedes Vorzeichens</translation>
    </message>
    <message>
        <source>No calibration in the period.</source>
        <translation>Keine Kalibrierung im Zeitraum.</translation>
    </message>
    <message>
        <source>Amplification and hindrance: the maximum-likelihood fit on every answer of that sign, ± its standard error; a bound when the answers do not locate the JND. Stored: the estimate the gain policy uses.</source>
        <translation>Verstärkung und Hemmung: die Maximum-Likelihood-Anpassung an alle Antworten dieses Vorzeichens, ± ihr Standardfehler; eine Schranke, wenn die Antworten den JND nicht eingrenzen. Gespeichert: die Schätzung, die die Verstärkungsregel verwendet.</translation>
    </message>
    <message>
        <source>Method</source>
        <translation>Methode</translation>
    </message>
    <message>
        <source>Stored</source>
        <translation>Gespeichert</translation>
    </message>
    <message>
        <source>Amplification</source>
        <translation>Verstärkung</translation>
    </message>
    <message>
        <source>Hindrance</source>
        <translation>Hemmung</translation>
    </message>
    <message>
        <source>Answers</source>
        <translation>Antworten</translation>
    </message>
    <message>
        <source>Charts</source>
        <translation>Diagramme</translation>
    </message>
    <message>
        <source>Gain and JND over the sessions</source>
        <translation>Verstärkung und JND über die Sitzungen</translation>
    </message>
    <message>
        <source>dB</source>
        <translation>dB</translation>
    </message>
    <message>
        <source>session gain</source>
        <translation>Verstärkung der Sitzung</translation>
    </message>
    <message>
        <source>JND (stored)</source>
        <translation>JND (gespeichert)</translation>
    </message>
    <message>
        <source>Success rate</source>
        <translation>Erfolgsquote</translation>
    </message>
    <message>
        <source>success (%)</source>
        <translation>Erfolg (%)</translation>
    </message>
    <message>
        <source>success rate</source>
        <translation>Erfolgsquote</translation>
    </message>
    <message>
        <source>Smoothness (SPARC, closer to 0 is smoother)</source>
        <translation>Glätte (SPARC, näher an 0 ist glatter)</translation>
    </message>
    <message>
        <source>mean SPARC</source>
        <translation>mittlerer SPARC</translation>
    </message>
    <message>
        <source>Movement time</source>
        <translation>Bewegungszeit</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>Zeit (s)</translation>
    </message>
    <message>
        <source>mean movement time</source>
        <translation>mittlere Bewegungszeit</translation>
    </message>
    <message>
        <source>Questionnaires and clinical scores</source>
        <translation>Fragebögen und klinische Scores</translation>
    </message>
    <message>
        <source>No questionnaire or clinical score in the period.</source>
        <translation>Kein Fragebogen und kein klinischer Score im Zeitraum.</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>%1 (%2, version %3)</source>
        <translation>%1 (%2, Version %3)</translation>
    </message>
    <message>
        <source>%1 side</source>
        <translation>Seite %1</translation>
    </message>
    <message>
        <source>range %1</source>
        <translation>Bereich %1</translation>
    </message>
    <message>
        <source>Unconfirmed: %1</source>
        <translation>Nicht bestätigt: %1</translation>
    </message>
    <message>
        <source>%1 further scales are in the CSV and FHIR exports.</source>
        <translation>%1 weitere Skalen stehen in den CSV- und FHIR-Exporten.</translation>
    </message>
    <message>
        <source>Assessment and plan</source>
        <translation>Beurteilung und Plan</translation>
    </message>
    <message>
        <source>Assessment</source>
        <translation>Beurteilung</translation>
    </message>
    <message>
        <source>Plan</source>
        <translation>Plan</translation>
    </message>
    <message>
        <source>Role: %1</source>
        <translation>Rolle: %1</translation>
    </message>
    <message>
        <source>Date:</source>
        <translation>Datum:</translation>
    </message>
    <message>
        <source>Signature:</source>
        <translation>Unterschrift:</translation>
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
        <translation>links</translation>
    </message>
    <message>
        <source>right</source>
        <translation>rechts</translation>
    </message>
    <message>
        <source>both</source>
        <translation>beide</translation>
    </message>
    <message>
        <source>none</source>
        <translation>keine</translation>
    </message>
    <message>
        <source>left-handed</source>
        <translation>Linkshänder</translation>
    </message>
    <message>
        <source>right-handed</source>
        <translation>Rechtshänder</translation>
    </message>
    <message>
        <source>ambidextrous</source>
        <translation>beidhändig</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>unbekannt</translation>
    </message>
    <message>
        <source>female</source>
        <translation>weiblich</translation>
    </message>
    <message>
        <source>male</source>
        <translation>männlich</translation>
    </message>
    <message>
        <source>other</source>
        <translation>divers</translation>
    </message>
    <message>
        <source>80 % of the JND (unnoticed help)</source>
        <translation>80 % der JND (unbemerkte Hilfe)</translation>
    </message>
    <message>
        <source>performance-based</source>
        <translation>leistungsabhängig</translation>
    </message>
    <message>
        <source>fixed gain</source>
        <translation>feste Verstärkung</translation>
    </message>
    <message>
        <source>administrator</source>
        <translation>Administrator</translation>
    </message>
    <message>
        <source>therapist</source>
        <translation>Therapeut</translation>
    </message>
    <message>
        <source>patient kiosk</source>
        <translation>Patientenkiosk</translation>
    </message>
    <message>
        <source>running</source>
        <translation>läuft</translation>
    </message>
    <message>
        <source>completed</source>
        <translation>abgeschlossen</translation>
    </message>
    <message>
        <source>stopped</source>
        <translation>angehalten</translation>
    </message>
    <message>
        <source>interrupted</source>
        <translation>unterbrochen</translation>
    </message>
    <message>
        <source>Give the program a name.</source>
        <translation>Geben Sie dem Programm einen Namen.</translation>
    </message>
    <message>
        <source>Choose at least one game.</source>
        <translation>Wählen Sie mindestens ein Spiel.</translation>
    </message>
    <message>
        <source>Between 1 and 21 sessions a week.</source>
        <translation>Zwischen 1 und 21 Sitzungen pro Woche.</translation>
    </message>
    <message>
        <source>Between 1 and 1000 trials a session.</source>
        <translation>Zwischen 1 und 1000 Versuchen pro Sitzung.</translation>
    </message>
    <message>
        <source>Choose a gain policy.</source>
        <translation>Wählen Sie eine Verstärkungsregel.</translation>
    </message>
    <message>
        <source>Between -20 and +20 dB.</source>
        <translation>Zwischen -20 und +20 dB.</translation>
    </message>
    <message>
        <source>The lowest gain is a hindrance limit: 0 dB or below.</source>
        <translation>Die niedrigste Verstärkung ist eine Hemmungsgrenze: 0 dB oder weniger.</translation>
    </message>
    <message>
        <source>The highest gain is an amplification limit: 0 dB or above.</source>
        <translation>Die höchste Verstärkung ist eine Verstärkungsgrenze: 0 dB oder mehr.</translation>
    </message>
    <message>
        <source>The gain must lie within the safety limits (%1 to %2).</source>
        <translation>Die Verstärkung muss innerhalb der Sicherheitsgrenzen liegen (%1 bis %2).</translation>
    </message>
    <message>
        <source>This policy needs the patient&apos;s JND: calibrate the patient first.</source>
        <translation>Diese Regel braucht die JND des Patienten: Kalibrieren Sie zuerst.</translation>
    </message>
    <message>
        <source>The gain %1 is above the patient&apos;s JND (%2): the patient will probably notice the distortion.</source>
        <translation>Die Verstärkung %1 liegt über der JND des Patienten (%2): Der Patient wird die Verzerrung wahrscheinlich bemerken.</translation>
    </message>
    <message>
        <source>The highest gain allowed (%1) is above the patient&apos;s JND (%2).</source>
        <translation>Die höchste erlaubte Verstärkung (%1) liegt über der JND des Patienten (%2).</translation>
    </message>
    <message>
        <source>The safety limits cut the policy&apos;s gain: it proposes %1, the limits allow at most %2.</source>
        <translation>Die Sicherheitsgrenzen kürzen die Verstärkung der Regel: Sie schlägt %1 vor, die Grenzen erlauben höchstens %2.</translation>
    </message>
    <message>
        <source>The safety limits leave a single gain: a performance-based policy cannot adapt it.</source>
        <translation>Die Sicherheitsgrenzen lassen nur eine Verstärkung zu: Eine leistungsabhängige Regel kann sie nicht anpassen.</translation>
    </message>
    <message>
        <source>Restoring the database…</source>
        <translation>Datenbank wird wiederhergestellt…</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>fehlgeschlagen</translation>
    </message>
    <message>
        <source>planned</source>
        <translation>geplant</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>abgesagt</translation>
    </message>
    <message>
        <source>exponential, near the body</source>
        <translation>exponentiell, nahe am Körper</translation>
    </message>
    <message>
        <source>cosine, near the body</source>
        <translation>Kosinus, nahe am Körper</translation>
    </message>
    <message>
        <source>uniform gain</source>
        <translation>gleichmäßige Verstärkung</translation>
    </message>
    <message>
        <source>Choose a distortion function.</source>
        <translation>Wählen Sie eine Verzerrungsfunktion.</translation>
    </message>
    <message>
        <source>Between -%1 and +%1 m.</source>
        <translation>Zwischen -%1 und +%1 m.</translation>
    </message>
    <message>
        <source>Between -%1 and +%1.</source>
        <translation>Zwischen -%1 und +%1.</translation>
    </message>
    <message>
        <source>Between %1 and %2 m.</source>
        <translation>Zwischen %1 und %2 m.</translation>
    </message>
    <message>
        <source>The gain policies adapt a uniform gain: an exponential or cosine distortion takes the fixed policy.</source>
        <translation>Die Verstärkungsstrategien passen eine gleichmäßige Verstärkung an: eine exponentielle oder Kosinus-Verzerrung verwendet die feste Strategie.</translation>
    </message>
    <message>
        <source>An exponential or cosine distortion has no uniform gain: set it to 0 dB.</source>
        <translation>Eine exponentielle oder Kosinus-Verzerrung hat keine gleichmäßige Verstärkung: setzen Sie sie auf 0 dB.</translation>
    </message>
    <message>
        <source>A strength of 0 leaves the movement as it is.</source>
        <translation>Eine Stärke von 0 lässt die Bewegung unverändert.</translation>
    </message>
    <message>
        <source>The cosine strength %1 m is beyond the action range / pi (%2 m): the displayed hand will move backwards while the real hand moves forwards.</source>
        <translation>Die Kosinus-Stärke %1 m übersteigt den Wirkungsbereich / pi (%2 m): die angezeigte Hand bewegt sich rückwärts, während die echte Hand vorwärts geht.</translation>
    </message>
    <message>
        <source>The distortion amplifies the movement but the safety limits allow no amplification (highest gain %1).</source>
        <translation>Die Verzerrung verstärkt die Bewegung, aber die Sicherheitsgrenzen erlauben keine Verstärkung (höchste Verstärkung %1).</translation>
    </message>
    <message>
        <source>The distortion hinders the movement but the safety limits allow no hindrance (lowest gain %1).</source>
        <translation>Die Verzerrung bremst die Bewegung, aber die Sicherheitsgrenzen erlauben kein Bremsen (niedrigste Verstärkung %1).</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::AdminPage</name>
    <message>
        <source>Administration</source>
        <translation>Verwaltung</translation>
    </message>
    <message>
        <source>&amp;Accounts</source>
        <translation>&amp;Konten</translation>
    </message>
    <message>
        <source>Audit &amp;log</source>
        <translation>&amp;Prüfprotokoll</translation>
    </message>
    <message>
        <source>&amp;Database</source>
        <translation>&amp;Datenbank</translation>
    </message>
    <message>
        <source>Accounts</source>
        <translation>Konten</translation>
    </message>
    <message>
        <source>&amp;Unlock the selected account</source>
        <translation>Ausgewähltes Konto &amp;entsperren</translation>
    </message>
    <message>
        <source>New account</source>
        <translation>Neues Konto</translation>
    </message>
    <message>
        <source>User &amp;name:</source>
        <translation>Benutzer&amp;name:</translation>
    </message>
    <message>
        <source>&amp;Full name:</source>
        <translation>&amp;Vollständiger Name:</translation>
    </message>
    <message>
        <source>&amp;Role:</source>
        <translation>&amp;Rolle:</translation>
    </message>
    <message>
        <source>&amp;Password:</source>
        <translation>&amp;Passwort:</translation>
    </message>
    <message>
        <source>Kiosk&apos;s &amp;patient:</source>
        <translation>&amp;Patient des Kiosks:</translation>
    </message>
    <message>
        <source>&amp;Create the account</source>
        <translation>Konto &amp;anlegen</translation>
    </message>
    <message>
        <source>%1 is unlocked.</source>
        <translation>%1 ist entsperrt.</translation>
    </message>
    <message>
        <source>Filter by user</source>
        <translation>Nach Benutzer filtern</translation>
    </message>
    <message>
        <source>Filter by patient number</source>
        <translation>Nach Patientennummer filtern</translation>
    </message>
    <message>
        <source>Only between these &amp;dates</source>
        <translation>Nur zwischen diesen &amp;Daten</translation>
    </message>
    <message>
        <source>From</source>
        <translation>Von</translation>
    </message>
    <message>
        <source>To (inclusive)</source>
        <translation>Bis (einschließlich)</translation>
    </message>
    <message>
        <source>&amp;User:</source>
        <translation>&amp;Benutzer:</translation>
    </message>
    <message>
        <source>&amp;Patient number:</source>
        <translation>&amp;Patientennummer:</translation>
    </message>
    <message>
        <source>From / to:</source>
        <translation>Von / bis:</translation>
    </message>
    <message>
        <source>Audit log</source>
        <translation>Prüfprotokoll</translation>
    </message>
    <message>
        <source>&amp;Back up…</source>
        <translation>&amp;Sichern…</translation>
    </message>
    <message>
        <source>&amp;Restore…</source>
        <translation>&amp;Wiederherstellen…</translation>
    </message>
    <message>
        <source>&amp;Check the database</source>
        <translation>Datenbank &amp;prüfen</translation>
    </message>
    <message>
        <source>Back up the database to</source>
        <translation>Datenbank sichern nach</translation>
    </message>
    <message>
        <source>SQLite (*.sqlite)</source>
        <translation>SQLite (*.sqlite)</translation>
    </message>
    <message>
        <source>Backed up to %1.</source>
        <translation>Gesichert nach %1.</translation>
    </message>
    <message>
        <source>Restore the database from</source>
        <translation>Datenbank wiederherstellen aus</translation>
    </message>
    <message>
        <source>Restore</source>
        <translation>Wiederherstellen</translation>
    </message>
    <message>
        <source>The database&apos;s content will be replaced by the backup %1. Everyone must sign in again. Continue?</source>
        <translation>Der Inhalt der Datenbank wird durch die Sicherung %1 ersetzt. Alle müssen sich neu anmelden. Fortfahren?</translation>
    </message>
    <message>
        <source>User name</source>
        <translation>Benutzername</translation>
    </message>
    <message>
        <source>Full name</source>
        <translation>Vollständiger Name</translation>
    </message>
    <message>
        <source>Role</source>
        <translation>Rolle</translation>
    </message>
    <message>
        <source>Patient</source>
        <translation>Patient</translation>
    </message>
    <message>
        <source>State</source>
        <translation>Zustand</translation>
    </message>
    <message>
        <source>inactive</source>
        <translation>inaktiv</translation>
    </message>
    <message>
        <source>locked</source>
        <translation>gesperrt</translation>
    </message>
    <message>
        <source>active</source>
        <translation>aktiv</translation>
    </message>
    <message>
        <source>(none: staff account)</source>
        <translation>(keiner: Personalkonto)</translation>
    </message>
    <message>
        <source>Database: %1</source>
        <translation>Datenbank: %1</translation>
    </message>
    <message>
        <source>Enter a user name.</source>
        <translation>Geben Sie einen Benutzernamen ein.</translation>
    </message>
    <message>
        <source>Enter the person&apos;s name.</source>
        <translation>Geben Sie den Namen der Person ein.</translation>
    </message>
    <message>
        <source>Choose a role.</source>
        <translation>Wählen Sie eine Rolle.</translation>
    </message>
    <message>
        <source>The password needs at least %1 characters.</source>
        <translation>Das Passwort braucht mindestens %1 Zeichen.</translation>
    </message>
    <message>
        <source>A kiosk account belongs to one patient.</source>
        <translation>Ein Kioskkonto gehört zu einem Patienten.</translation>
    </message>
    <message>
        <source>Only a kiosk account belongs to a patient.</source>
        <translation>Nur ein Kioskkonto gehört zu einem Patienten.</translation>
    </message>
    <message>
        <source>This user name is already taken.</source>
        <translation>Dieser Benutzername ist bereits vergeben.</translation>
    </message>
    <message>
        <source>Account %1 created.</source>
        <translation>Konto %1 angelegt.</translation>
    </message>
    <message>
        <source>Backing up the database…</source>
        <translation>Datenbank wird gesichert…</translation>
    </message>
    <message>
        <source>Checking the database…</source>
        <translation>Datenbank wird geprüft…</translation>
    </message>
    <message>
        <source>The database is intact (schema version %1).</source>
        <translation>Die Datenbank ist intakt (Schemaversion %1).</translation>
    </message>
    <message>
        <source>The database has problems:</source>
        <translation>Die Datenbank hat Probleme:</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::AuditLogModel</name>
    <message>
        <source>When</source>
        <translation>Wann</translation>
    </message>
    <message>
        <source>Who</source>
        <translation>Wer</translation>
    </message>
    <message>
        <source>Action</source>
        <translation>Aktion</translation>
    </message>
    <message>
        <source>Table</source>
        <translation>Tabelle</translation>
    </message>
    <message>
        <source>Row</source>
        <translation>Zeile</translation>
    </message>
    <message>
        <source>Patient</source>
        <translation>Patient</translation>
    </message>
    <message>
        <source>Details</source>
        <translation>Details</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::CalibrationPage</name>
    <message>
        <source>%1: no answers</source>
        <translation>%1: keine Antworten</translation>
    </message>
    <message>
        <source>%1: below %2 (%3 answers; every level presented was noticed)</source>
        <translation>%1: unter %2 (%3 Antworten; jede gezeigte Stufe wurde bemerkt)</translation>
    </message>
    <message>
        <source>%1: above %2 (%3 answers; no level presented was noticed)</source>
        <translation>%1: über %2 (%3 Antworten; keine gezeigte Stufe wurde bemerkt)</translation>
    </message>
    <message>
        <source>%1: %2 ± %3 dB (%4 answers)</source>
        <translation>%1: %2 ± %3 dB (%4 Antworten)</translation>
    </message>
    <message>
        <source>Output of the calibration game</source>
        <translation>Ausgabe des Kalibrierungsspiels</translation>
    </message>
    <message>
        <source>Answers and fitted psychometric curves</source>
        <translation>Antworten und angepasste psychometrische Kurven</translation>
    </message>
    <message>
        <source>Calibration of %1</source>
        <translation>Kalibrierung von %1</translation>
    </message>
    <message>
        <source>No calibration yet.</source>
        <translation>Noch keine Kalibrierung.</translation>
    </message>
    <message>
        <source>Calibrated %1. JND fitted on every answer:
%2
%3</source>
        <translation>Kalibriert am %1. JND aus allen Antworten angepasst:
%2
%3</translation>
    </message>
    <message>
        <source>Amplification</source>
        <translation>Verstärkung</translation>
    </message>
    <message>
        <source>Hindrance</source>
        <translation>Hemmung</translation>
    </message>
    <message>
        <source>Share of answers “I noticed a distortion”</source>
        <translation>Anteil der Antworten „Ich habe eine Verzerrung bemerkt“</translation>
    </message>
    <message>
        <source>Distortion |gain| (dB)</source>
        <translation>Verzerrung |Verstärkung| (dB)</translation>
    </message>
    <message>
        <source>P(noticed)</source>
        <translation>P(bemerkt)</translation>
    </message>
    <message>
        <source>%1 answers</source>
        <translation>Antworten: %1</translation>
    </message>
    <message>
        <source>%1 fit</source>
        <translation>Anpassung: %1</translation>
    </message>
    <message>
        <source>Where the calibration is played</source>
        <translation>Wo die Kalibrierung gespielt wird</translation>
    </message>
    <message>
        <source>&amp;Start the calibration</source>
        <translation>Kalibrierung &amp;starten</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::DatabaseLocationForm</name>
    <message>
        <source>Database location (used at the next start)</source>
        <translation>Speicherort der Datenbank (gilt ab dem nächsten Start)</translation>
    </message>
    <message>
        <source>SQLite file on this computer</source>
        <translation>SQLite-Datei auf diesem Computer</translation>
    </message>
    <message>
        <source>PostgreSQL server (several workstations)</source>
        <translation>PostgreSQL-Server (mehrere Arbeitsplätze)</translation>
    </message>
    <message>
        <source>Keep the password in this user&apos;s password file (%1), readable by this user only</source>
        <translation>Passwort in der Passwortdatei dieses Benutzers speichern (%1), nur für ihn lesbar</translation>
    </message>
    <message>
        <source>&amp;Kind:</source>
        <translation>&amp;Art:</translation>
    </message>
    <message>
        <source>SQLite &amp;file:</source>
        <translation>SQLite-&amp;Datei:</translation>
    </message>
    <message>
        <source>&amp;Server:</source>
        <translation>&amp;Server:</translation>
    </message>
    <message>
        <source>P&amp;ort:</source>
        <translation>P&amp;ort:</translation>
    </message>
    <message>
        <source>Database &amp;name:</source>
        <translation>Datenbank&amp;name:</translation>
    </message>
    <message>
        <source>&amp;User:</source>
        <translation>&amp;Benutzer:</translation>
    </message>
    <message>
        <source>&amp;Password:</source>
        <translation>&amp;Passwort:</translation>
    </message>
    <message>
        <source>&amp;Test connection</source>
        <translation>Verbindung &amp;testen</translation>
    </message>
    <message>
        <source>S&amp;witch to this database</source>
        <translation>Zu dieser Datenbank &amp;wechseln</translation>
    </message>
    <message>
        <source>The stored PostgreSQL connection held a password: it was removed from the settings. Give the password below and keep it in the password file, or set PGPASSWORD, then test the connection.</source>
        <translation>Die gespeicherte PostgreSQL-Verbindung enthielt ein Passwort: Es wurde aus den Einstellungen entfernt. Geben Sie das Passwort unten ein und speichern Sie es in der Passwortdatei, oder setzen Sie PGPASSWORD, und testen Sie dann die Verbindung.</translation>
    </message>
    <message>
        <source>The stored PostgreSQL connection could not be read and was removed: enter the server again.</source>
        <translation>Die gespeicherte PostgreSQL-Verbindung war nicht lesbar und wurde entfernt: Geben Sie den Server erneut ein.</translation>
    </message>
    <message>
        <source>Enter the server&apos;s name or address.</source>
        <translation>Geben Sie den Namen oder die Adresse des Servers ein.</translation>
    </message>
    <message>
        <source>A server name has no spaces, quotes, &apos;;&apos;, &apos;=&apos; or &apos;/&apos;.</source>
        <translation>Ein Servername enthält keine Leerzeichen, Anführungszeichen, „;“, „=“ oder „/“.</translation>
    </message>
    <message>
        <source>A port is a number from 1 to 65535 (usually 5432).</source>
        <translation>Ein Port ist eine Zahl von 1 bis 65535 (meist 5432).</translation>
    </message>
    <message>
        <source>Enter the database&apos;s name.</source>
        <translation>Geben Sie den Namen der Datenbank ein.</translation>
    </message>
    <message>
        <source>A database name has no spaces, quotes, &apos;;&apos;, &apos;=&apos; or &apos;/&apos;.</source>
        <translation>Ein Datenbankname enthält keine Leerzeichen, Anführungszeichen, „;“, „=“ oder „/“.</translation>
    </message>
    <message>
        <source>Enter the user the workstation connects as.</source>
        <translation>Geben Sie den Benutzer ein, als der sich dieser Arbeitsplatz verbindet.</translation>
    </message>
    <message>
        <source>A user name has no spaces, quotes, &apos;;&apos;, &apos;=&apos; or &apos;/&apos;.</source>
        <translation>Ein Benutzername enthält keine Leerzeichen, Anführungszeichen, „;“, „=“ oder „/“.</translation>
    </message>
    <message>
        <source>A password has no line break.</source>
        <translation>Ein Passwort enthält keinen Zeilenumbruch.</translation>
    </message>
    <message>
        <source>Enter the password to keep.</source>
        <translation>Geben Sie das zu speichernde Passwort ein.</translation>
    </message>
    <message>
        <source>Correct the fields marked above.</source>
        <translation>Korrigieren Sie die oben markierten Felder.</translation>
    </message>
    <message>
        <source>Connecting to %1…</source>
        <translation>Verbindung mit %1…</translation>
    </message>
    <message>
        <source>The connection failed: %1</source>
        <translation>Die Verbindung ist fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>Connected. The database is empty: the next start sets up a new clinic in it (its first administrator, or the demonstration clinic).</source>
        <translation>Verbunden. Die Datenbank ist leer: Der nächste Start richtet darin eine neue Klinik ein (ihren ersten Administrator oder die Demonstrationsklinik).</translation>
    </message>
    <message>
        <source>Connected. The database is at schema version %1: the next start migrates it to version %2, keeping every row. Back it up first.</source>
        <translation>Verbunden. Die Datenbank hat die Schemaversion %1: Der nächste Start migriert sie auf Version %2 und behält jede Zeile. Sichern Sie sie zuerst.</translation>
    </message>
    <message>
        <source>Connected. The database is at schema version %1, this build&apos;s.</source>
        <translation>Verbunden. Die Datenbank hat die Schemaversion %1, die dieser Programmversion.</translation>
    </message>
    <message>
        <source>Test the connection first.</source>
        <translation>Testen Sie zuerst die Verbindung.</translation>
    </message>
    <message>
        <source>The password could not be kept: %1</source>
        <translation>Das Passwort konnte nicht gespeichert werden: %1</translation>
    </message>
    <message>
        <source>Saved: the dashboard opens %1 at its next start.</source>
        <translation>Gespeichert: Das Dashboard öffnet %1 beim nächsten Start.</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::ExportDialog</name>
    <message>
        <source>Export %1</source>
        <translation>%1 exportieren</translation>
    </message>
    <message>
        <source>Progress report (PDF)</source>
        <translation>Verlaufsbericht (PDF)</translation>
    </message>
    <message>
        <source>Tables (CSV, a new folder)</source>
        <translation>Tabellen (CSV, ein neuer Ordner)</translation>
    </message>
    <message>
        <source>FHIR R4 bundle (JSON)</source>
        <translation>FHIR-R4-Bundle (JSON)</translation>
    </message>
    <message>
        <source>&amp;Format:</source>
        <translation>&amp;Format:</translation>
    </message>
    <message>
        <source>&amp;To:</source>
        <translation>&amp;Bis:</translation>
    </message>
    <message>
        <source>Identity:</source>
        <translation>Identität:</translation>
    </message>
    <message>
        <source>Empty: a box to write in on the printed report</source>
        <translation>Leer: ein Feld zum Ausfüllen auf dem gedruckten Bericht</translation>
    </message>
    <message>
        <source>&amp;Assessment:</source>
        <translation>Beurteil&amp;ung:</translation>
    </message>
    <message>
        <source>&amp;Plan:</source>
        <translation>&amp;Plan:</translation>
    </message>
    <message>
        <source>&amp;Browse…</source>
        <translation>&amp;Durchsuchen…</translation>
    </message>
    <message>
        <source>&amp;Save to:</source>
        <translation>&amp;Speichern unter:</translation>
    </message>
    <message>
        <source>Save to</source>
        <translation>Speichern unter</translation>
    </message>
    <message>
        <source>&amp;Export</source>
        <translation>&amp;Exportieren</translation>
    </message>
    <message>
        <source>Export to</source>
        <translation>Exportieren nach</translation>
    </message>
    <message>
        <source>Only staff can export patient data.</source>
        <translation>Nur das Personal kann Patientendaten exportieren.</translation>
    </message>
    <message>
        <source>The period starts after it ends.</source>
        <translation>Der Zeitraum beginnt nach seinem Ende.</translation>
    </message>
    <message>
        <source>Choose where to save the export.</source>
        <translation>Wählen Sie, wo der Export gespeichert wird.</translation>
    </message>
    <message>
        <source>Exporting %1…</source>
        <translation>%1 wird exportiert…</translation>
    </message>
    <message>
        <source>The export failed, nothing was written to %1: %2</source>
        <translation>Der Export ist fehlgeschlagen, nach %1 wurde nichts geschrieben: %2</translation>
    </message>
    <message>
        <source>Exported the progress report of %1 to %2 (%3 pages).</source>
        <translation>Verlaufsbericht von %1 nach %2 exportiert (%3 Seiten).</translation>
    </message>
    <message>
        <source>Exported %1 to %2.</source>
        <translation>%1 nach %2 exportiert.</translation>
    </message>
    <message>
        <source>Fro&amp;m:</source>
        <translation>&amp;Von:</translation>
    </message>
    <message>
        <source>Include the patient&apos;s &amp;name (identified export)</source>
        <translation>Den &amp;Namen des Patienten einschließen (identifizierter Export)</translation>
    </message>
    <message>
        <source>S&amp;igned by:</source>
        <translation>Unter&amp;zeichnet von:</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::FirstRunDialog</name>
    <message>
        <source>Welcome to EgoReach</source>
        <translation>Willkommen bei EgoReach</translation>
    </message>
    <message>
        <source>There is no clinical database yet. It will be created at:</source>
        <translation>Es gibt noch keine klinische Datenbank. Sie wird hier angelegt:</translation>
    </message>
    <message>
        <source>A new clinic with its first administrator</source>
        <translation>Eine neue Klinik mit ihrem ersten Administrator</translation>
    </message>
    <message>
        <source>&amp;User name:</source>
        <translation>&amp;Benutzername:</translation>
    </message>
    <message>
        <source>&amp;Password:</source>
        <translation>&amp;Passwort:</translation>
    </message>
    <message>
        <source>&amp;Repeat the password:</source>
        <translation>Passwort &amp;wiederholen:</translation>
    </message>
    <message>
        <source>&amp;Create the clinic</source>
        <translation>Klinik &amp;anlegen</translation>
    </message>
    <message>
        <source>Or try the product first</source>
        <translation>Oder probieren Sie das Produkt zuerst aus</translation>
    </message>
    <message>
        <source>The demonstration clinic has patients with simulated sessions.</source>
        <translation>Die Demonstrationsklinik hat Patienten mit simulierten Sitzungen.</translation>
    </message>
    <message>
        <source>Open the &amp;demonstration clinic</source>
        <translation>&amp;Demonstrationsklinik öffnen</translation>
    </message>
    <message>
        <source>Demonstration clinic</source>
        <translation>Demonstrationsklinik</translation>
    </message>
    <message>
        <source>Sign in with one of these accounts:
%1</source>
        <translation>Melden Sie sich mit einem dieser Konten an:
%1</translation>
    </message>
    <message>
        <source>Enter a user name.</source>
        <translation>Geben Sie einen Benutzernamen ein.</translation>
    </message>
    <message>
        <source>The password needs at least %1 characters.</source>
        <translation>Das Passwort braucht mindestens %1 Zeichen.</translation>
    </message>
    <message>
        <source>The two passwords differ.</source>
        <translation>Die beiden Passwörter unterscheiden sich.</translation>
    </message>
    <message>
        <source>Building the demonstration clinic…</source>
        <translation>Demonstrationsklinik wird aufgebaut…</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::GameProcess</name>
    <message>
        <source>The game could not be started (%1).</source>
        <translation>Das Spiel konnte nicht gestartet werden (%1).</translation>
    </message>
    <message>
        <source>The game stopped unexpectedly (crashed or was killed).</source>
        <translation>Das Spiel wurde unerwartet beendet (abgestürzt oder abgebrochen).</translation>
    </message>
    <message>
        <source>The game ended with an error (exit status %1): %2</source>
        <translation>Das Spiel endete mit einem Fehler (Exit-Status %1): %2</translation>
    </message>
    <message>
        <source>no message</source>
        <translation>keine Meldung</translation>
    </message>
    <message>
        <source>The session was stopped early; its committed trials are kept.</source>
        <translation>Die Sitzung wurde vorzeitig beendet; ihre gespeicherten Durchgänge bleiben erhalten.</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::InstrumentForm</name>
    <message>
        <source>Official wording of the instrument.</source>
        <translation>Offizieller Wortlaut des Instruments.</translation>
    </message>
    <message>
        <source>Item texts in our own words, not the authors&apos; wording.</source>
        <translation>Itemtexte in eigenen Worten, nicht im Wortlaut der Autoren.</translation>
    </message>
    <message>
        <source>Unconfirmed in the published sources, the scores depend on it:</source>
        <translation>In den veröffentlichten Quellen nicht bestätigt, die Werte hängen davon ab:</translation>
    </message>
    <message>
        <source>Scores</source>
        <translation>Werte</translation>
    </message>
    <message>
        <source>unconfirmed, see the note above</source>
        <translation>unbestätigt, siehe Hinweis oben</translation>
    </message>
    <message>
        <source>No answer: every item needs one.</source>
        <translation>Keine Antwort: jedes Item braucht eine.</translation>
    </message>
    <message>
        <source>Some items have no answer.</source>
        <translation>Einige Items haben keine Antwort.</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::ItemInput</name>
    <message>
        <source>not entered</source>
        <translation>nicht eingegeben</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::KioskPage</name>
    <message>
        <source>Hello! Today&apos;s exercises</source>
        <translation>Hallo! Die Übungen von heute</translation>
    </message>
    <message>
        <source>Nothing is prescribed for today. Please ask your therapist.</source>
        <translation>Für heute ist nichts verordnet. Bitte fragen Sie Ihren Therapeuten.</translation>
    </message>
    <message>
        <source>Start: %1</source>
        <translation>Starten: %1</translation>
    </message>
    <message>
        <source>Well done, the session is over.</source>
        <translation>Gut gemacht, die Sitzung ist vorbei.</translation>
    </message>
    <message>
        <source>The session is running…</source>
        <translation>Die Sitzung läuft…</translation>
    </message>
    <message>
        <source>The questionnaire is not available.</source>
        <translation>Der Fragebogen ist nicht verfügbar.</translation>
    </message>
    <message>
        <source>Thank you, your answers are saved.</source>
        <translation>Danke, Ihre Antworten sind gespeichert.</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::KioskQuestionnaire</name>
    <message>
        <source>Thank you! Send your answers?</source>
        <translation>Danke! Ihre Antworten senden?</translation>
    </message>
    <message>
        <source>You can go back to change an answer.</source>
        <translation>Sie können zurückgehen, um eine Antwort zu ändern.</translation>
    </message>
    <message>
        <source>Back</source>
        <translation>Zurück</translation>
    </message>
    <message>
        <source>Next</source>
        <translation>Weiter</translation>
    </message>
    <message>
        <source>Send my answers</source>
        <translation>Meine Antworten senden</translation>
    </message>
    <message>
        <source>Question %1 of %2</source>
        <translation>Frage %1 von %2</translation>
    </message>
    <message>
        <source>Please choose an answer.</source>
        <translation>Bitte wählen Sie eine Antwort.</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::LockPage</name>
    <message>
        <source>The screen is locked</source>
        <translation>Der Bildschirm ist gesperrt</translation>
    </message>
    <message>
        <source>Password</source>
        <translation>Passwort</translation>
    </message>
    <message>
        <source>&amp;Password:</source>
        <translation>&amp;Passwort:</translation>
    </message>
    <message>
        <source>&amp;Unlock</source>
        <translation>&amp;Entsperren</translation>
    </message>
    <message>
        <source>S&amp;witch user</source>
        <translation>Benutzer &amp;wechseln</translation>
    </message>
    <message>
        <source>Signed in: %1</source>
        <translation>Angemeldet: %1</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::LoginDialog</name>
    <message>
        <source>This account is locked after too many wrong passwords. Try again later or ask an administrator to unlock it.</source>
        <translation>Dieses Konto ist nach zu vielen falschen Passwörtern gesperrt. Versuchen Sie es später erneut oder bitten Sie einen Administrator, es zu entsperren.</translation>
    </message>
    <message>
        <source>Wrong user name or password.</source>
        <translation>Falscher Benutzername oder falsches Passwort.</translation>
    </message>
    <message>
        <source>EgoReach — sign in</source>
        <translation>EgoReach — Anmeldung</translation>
    </message>
    <message>
        <source>Sign in with your EgoReach account.</source>
        <translation>Melden Sie sich mit Ihrem EgoReach-Konto an.</translation>
    </message>
    <message>
        <source>User name</source>
        <translation>Benutzername</translation>
    </message>
    <message>
        <source>Password</source>
        <translation>Passwort</translation>
    </message>
    <message>
        <source>&amp;User name:</source>
        <translation>&amp;Benutzername:</translation>
    </message>
    <message>
        <source>&amp;Password:</source>
        <translation>&amp;Passwort:</translation>
    </message>
    <message>
        <source>&amp;Sign in</source>
        <translation>&amp;Anmelden</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::MainWindow</name>
    <message>
        <source>EgoReach dashboard</source>
        <translation>EgoReach-Dashboard</translation>
    </message>
    <message>
        <source>Signed in as %1 (%2)</source>
        <translation>Angemeldet als %1 (%2)</translation>
    </message>
    <message>
        <source>&amp;Dashboard</source>
        <translation>&amp;Dashboard</translation>
    </message>
    <message>
        <source>&amp;Lock the screen</source>
        <translation>Bildschirm &amp;sperren</translation>
    </message>
    <message>
        <source>&amp;Sign out</source>
        <translation>&amp;Abmelden</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>&amp;Patients</source>
        <translation>&amp;Patienten</translation>
    </message>
    <message>
        <source>Patient &amp;list</source>
        <translation>Patienten&amp;liste</translation>
    </message>
    <message>
        <source>&amp;New patient…</source>
        <translation>&amp;Neuer Patient…</translation>
    </message>
    <message>
        <source>&amp;Overview</source>
        <translation>&amp;Übersicht</translation>
    </message>
    <message>
        <source>P&amp;rogram</source>
        <translation>P&amp;rogramm</translation>
    </message>
    <message>
        <source>Pro&amp;gress</source>
        <translation>&amp;Verlauf</translation>
    </message>
    <message>
        <source>&amp;Questionnaires and scales</source>
        <translation>&amp;Fragebögen und Skalen</translation>
    </message>
    <message>
        <source>&amp;Administration</source>
        <translation>&amp;Verwaltung</translation>
    </message>
    <message>
        <source>&amp;Accounts, audit log and database</source>
        <translation>&amp;Konten, Prüfprotokoll und Datenbank</translation>
    </message>
    <message>
        <source>&amp;Settings</source>
        <translation>&amp;Einstellungen</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Sprache</translation>
    </message>
    <message>
        <source>The system&apos;s language</source>
        <translation>Die Sprache des Systems</translation>
    </message>
    <message>
        <source>&amp;Idle time before locking…</source>
        <translation>&amp;Leerlaufzeit bis zur Sperre…</translation>
    </message>
    <message>
        <source>Screen lock</source>
        <translation>Bildschirmsperre</translation>
    </message>
    <message>
        <source>Lock the screen after this many idle minutes (0: never):</source>
        <translation>Bildschirm nach so vielen Minuten ohne Eingabe sperren (0: nie):</translation>
    </message>
    <message>
        <source>&amp;Calibration</source>
        <translation>&amp;Kalibrierung</translation>
    </message>
    <message>
        <source>Restored from %1. The replaced database is kept as %2.</source>
        <translation>Wiederhergestellt aus %1. Die ersetzte Datenbank ist als %2 aufbewahrt.</translation>
    </message>
    <message>
        <source>(nothing to keep)</source>
        <translation>(nichts aufzubewahren)</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::PatientForm</name>
    <message>
        <source>Edit patient</source>
        <translation>Patient bearbeiten</translation>
    </message>
    <message>
        <source>New patient</source>
        <translation>Neuer Patient</translation>
    </message>
    <message>
        <source>optional; identifying, shown only when asked for</source>
        <translation>optional; identifizierend, nur auf Anfrage angezeigt</translation>
    </message>
    <message>
        <source>optional, e.g. 1956</source>
        <translation>optional, z. B. 1956</translation>
    </message>
    <message>
        <source>optional, metres, e.g. 1.72</source>
        <translation>optional, in Metern, z. B. 1,72</translation>
    </message>
    <message>
        <source>&amp;Pseudonym:</source>
        <translation>&amp;Pseudonym:</translation>
    </message>
    <message>
        <source>Full &amp;name:</source>
        <translation>Vollständiger &amp;Name:</translation>
    </message>
    <message>
        <source>&amp;Year of birth:</source>
        <translation>&amp;Geburtsjahr:</translation>
    </message>
    <message>
        <source>Se&amp;x:</source>
        <translation>Ge&amp;schlecht:</translation>
    </message>
    <message>
        <source>&amp;Handedness:</source>
        <translation>&amp;Händigkeit:</translation>
    </message>
    <message>
        <source>&amp;Affected side:</source>
        <translation>&amp;Betroffene Seite:</translation>
    </message>
    <message>
        <source>H&amp;eight (m):</source>
        <translation>Kör&amp;pergröße (m):</translation>
    </message>
    <message>
        <source>N&amp;otes:</source>
        <translation>N&amp;otizen:</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Speichern</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Enter a pseudonym.</source>
        <translation>Geben Sie ein Pseudonym ein.</translation>
    </message>
    <message>
        <source>Enter a year between %1 and %2.</source>
        <translation>Geben Sie ein Jahr zwischen %1 und %2 ein.</translation>
    </message>
    <message>
        <source>Another patient already has this pseudonym.</source>
        <translation>Ein anderer Patient hat bereits dieses Pseudonym.</translation>
    </message>
    <message>
        <source>A pseudonym has at most %1 characters (an accented letter counts as two).</source>
        <translation>Ein Pseudonym hat höchstens %1 Zeichen (ein Umlaut zählt doppelt).</translation>
    </message>
    <message>
        <source>Enter the standing height in metres, more than %1 and less than %2.</source>
        <translation>Geben Sie die Körpergröße im Stehen in Metern an, mehr als %1 und weniger als %2.</translation>
    </message>
    <message>
        <source>Default body of the height</source>
        <translation>Standardkörper der Größe</translation>
    </message>
    <message>
        <source>Measured with a tape</source>
        <translation>Mit dem Maßband gemessen</translation>
    </message>
    <message>
        <source>Read from a calibration recording</source>
        <translation>Aus einer Kalibrierungsaufnahme gelesen</translation>
    </message>
    <message>
        <source>metres, shoulder joint to shoulder joint</source>
        <translation>Meter, Schultergelenk zu Schultergelenk</translation>
    </message>
    <message>
        <source>metres, shoulder joint to elbow</source>
        <translation>Meter, Schultergelenk bis Ellbogen</translation>
    </message>
    <message>
        <source>metres, elbow to wrist</source>
        <translation>Meter, Ellbogen bis Handgelenk</translation>
    </message>
    <message>
        <source>&amp;Read a recording…</source>
        <translation>Aufnahme &amp;lesen…</translation>
    </message>
    <message>
        <source>&amp;Body:</source>
        <translation>&amp;Körper:</translation>
    </message>
    <message>
        <source>Calibration recording:</source>
        <translation>Kalibrierungsaufnahme:</translation>
    </message>
    <message>
        <source>Shoulder &amp;width (m):</source>
        <translation>Schulter&amp;breite (m):</translation>
    </message>
    <message>
        <source>&amp;Upper arm (m):</source>
        <translation>&amp;Oberarm (m):</translation>
    </message>
    <message>
        <source>&amp;Forearm (m):</source>
        <translation>&amp;Unterarm (m):</translation>
    </message>
    <message>
        <source>Calibration recording</source>
        <translation>Kalibrierungsaufnahme</translation>
    </message>
    <message>
        <source>BVH recordings (*.bvh)</source>
        <translation>BVH-Aufnahmen (*.bvh)</translation>
    </message>
    <message>
        <source>No recording read yet.</source>
        <translation>Noch keine Aufnahme gelesen.</translation>
    </message>
    <message>
        <source>This recording cannot give the body: %1</source>
        <translation>Diese Aufnahme kann den Körper nicht liefern: %1</translation>
    </message>
    <message>
        <source>Read the patient&apos;s calibration recording, or choose another body.</source>
        <translation>Lesen Sie die Kalibrierungsaufnahme des Patienten, oder wählen Sie einen anderen Körper.</translation>
    </message>
    <message>
        <source>A measured body needs the standing height.</source>
        <translation>Ein gemessener Körper braucht die Körpergröße im Stehen.</translation>
    </message>
    <message>
        <source>Enter the length in metres, more than %1 and less than %2.</source>
        <translation>Geben Sie die Länge in Metern ein, mehr als %1 und weniger als %2.</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::PatientListModel</name>
    <message>
        <source>never</source>
        <translation>nie</translation>
    </message>
    <message>
        <source>Pseudonym</source>
        <translation>Pseudonym</translation>
    </message>
    <message>
        <source>Affected side</source>
        <translation>Betroffene Seite</translation>
    </message>
    <message>
        <source>Sessions</source>
        <translation>Sitzungen</translation>
    </message>
    <message>
        <source>Last session</source>
        <translation>Letzte Sitzung</translation>
    </message>
    <message>
        <source>%1 (archived)</source>
        <translation>%1 (archiviert)</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::PatientListPage</name>
    <message>
        <source>&amp;Search:</source>
        <translation>&amp;Suchen:</translation>
    </message>
    <message>
        <source>Pseudonym</source>
        <translation>Pseudonym</translation>
    </message>
    <message>
        <source>Search patients by pseudonym</source>
        <translation>Patienten nach Pseudonym suchen</translation>
    </message>
    <message>
        <source>&amp;New patient…</source>
        <translation>&amp;Neuer Patient…</translation>
    </message>
    <message>
        <source>&amp;Open</source>
        <translation>&amp;Öffnen</translation>
    </message>
    <message>
        <source>Patients</source>
        <translation>Patienten</translation>
    </message>
    <message>
        <source>Which patients to list</source>
        <translation>Welche Patienten aufgelistet werden</translation>
    </message>
    <message>
        <source>Patients in care</source>
        <translation>Patienten in Behandlung</translation>
    </message>
    <message>
        <source>Archived patients</source>
        <translation>Archivierte Patienten</translation>
    </message>
    <message>
        <source>All patients</source>
        <translation>Alle Patienten</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::PatientPage</name>
    <message>
        <source>&amp;Edit…</source>
        <translation>&amp;Bearbeiten…</translation>
    </message>
    <message>
        <source>P&amp;rogram…</source>
        <translation>P&amp;rogramm…</translation>
    </message>
    <message>
        <source>Pro&amp;gress</source>
        <translation>&amp;Verlauf</translation>
    </message>
    <message>
        <source>Active program</source>
        <translation>Aktives Programm</translation>
    </message>
    <message>
        <source>Detection threshold (JND)</source>
        <translation>Wahrnehmungsschwelle (JND)</translation>
    </message>
    <message>
        <source>Next session&apos;s gain</source>
        <translation>Verstärkung der nächsten Sitzung</translation>
    </message>
    <message>
        <source>Last sessions</source>
        <translation>Letzte Sitzungen</translation>
    </message>
    <message>
        <source>born %1</source>
        <translation>geboren %1</translation>
    </message>
    <message>
        <source>affected side: %1</source>
        <translation>betroffene Seite: %1</translation>
    </message>
    <message>
        <source>height %1 m</source>
        <translation>Größe %1 m</translation>
    </message>
    <message>
        <source>%1
Games: %2
%3 sessions a week, %4 trials each
Policy: %5
Safety limits: %6 to %7</source>
        <translation>%1
Spiele: %2
%3 Sitzungen pro Woche, je %4 Versuche
Regel: %5
Sicherheitsgrenzen: %6 bis %7</translation>
    </message>
    <message>
        <source>No program prescribed.</source>
        <translation>Kein Programm verordnet.</translation>
    </message>
    <message>
        <source>below %1 (noticed at every level presented)</source>
        <translation>unter %1 (auf jeder gezeigten Stufe bemerkt)</translation>
    </message>
    <message>
        <source>above %1 (unnoticed at every level presented)</source>
        <translation>über %1 (auf keiner gezeigten Stufe bemerkt)</translation>
    </message>
    <message>
        <source>Amplification: %1
Hindrance: not measured
Calibrated %2</source>
        <translation>Verstärkung: %1
Hemmung: nicht gemessen
Kalibriert am %2</translation>
    </message>
    <message>
        <source>Not calibrated yet.</source>
        <translation>Noch nicht kalibriert.</translation>
    </message>
    <message>
        <source>Unknown</source>
        <translation>Unbekannt</translation>
    </message>
    <message>
        <source>No gain can be chosen yet</source>
        <translation>Noch kann keine Verstärkung gewählt werden</translation>
    </message>
    <message>
        <source>Started</source>
        <translation>Beginn</translation>
    </message>
    <message>
        <source>Game</source>
        <translation>Spiel</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <source>Trials</source>
        <translation>Versuche</translation>
    </message>
    <message>
        <source>Success</source>
        <translation>Erfolg</translation>
    </message>
    <message>
        <source>Mean gain</source>
        <translation>Mittlere Verstärkung</translation>
    </message>
    <message>
        <source>80 % of the amplification JND (%1) gives %2.</source>
        <translation>80 % der Verstärkungs-JND (%1) ergeben %2.</translation>
    </message>
    <message>
        <source>Performance-based: the first session starts at %1.</source>
        <translation>Leistungsabhängig: Die erste Sitzung beginnt bei %1.</translation>
    </message>
    <message>
        <source>Performance-based: after %1 successes in %2 trials at %3, the policy proposes %4.</source>
        <translation>Leistungsabhängig: Nach %1 Erfolgen in %2 Versuchen bei %3 schlägt die Regel %4 vor.</translation>
    </message>
    <message>
        <source>The program&apos;s fixed gain: %1.</source>
        <translation>Die feste Verstärkung des Programms: %1.</translation>
    </message>
    <message>
        <source>The safety limits (%1 to %2, at most %3 of change from the last session) bring it to %4.</source>
        <translation>Die Sicherheitsgrenzen (%1 bis %2, höchstens %3 Änderung seit der letzten Sitzung) setzen sie auf %4.</translation>
    </message>
    <message>
        <source>&amp;Calibration…</source>
        <translation>&amp;Kalibrierung…</translation>
    </message>
    <message>
        <source>Session</source>
        <translation>Sitzung</translation>
    </message>
    <message>
        <source>Game of the session</source>
        <translation>Spiel der Sitzung</translation>
    </message>
    <message>
        <source>Where the session is played</source>
        <translation>Wo die Sitzung gespielt wird</translation>
    </message>
    <message>
        <source>&amp;Start the session</source>
        <translation>Sitzung &amp;starten</translation>
    </message>
    <message>
        <source>Archive %1? The record is kept and exported, but the patient leaves the list and gets no new program or session until restored.</source>
        <translation>%1 archivieren? Die Akte bleibt erhalten und wird exportiert, aber der Patient verlässt die Liste und erhält bis zur Wiederherstellung kein neues Programm und keine neue Sitzung.</translation>
    </message>
    <message>
        <source>Restore %1 to the patients in care?</source>
        <translation>%1 wieder zu den Patienten in Behandlung nehmen?</translation>
    </message>
    <message>
        <source>Archive the patient</source>
        <translation>Patienten archivieren</translation>
    </message>
    <message>
        <source>Restore the patient</source>
        <translation>Patienten wiederherstellen</translation>
    </message>
    <message>
        <source>Res&amp;tore</source>
        <translation>Wieder&amp;herstellen</translation>
    </message>
    <message>
        <source>&amp;Archive…</source>
        <translation>&amp;Archivieren…</translation>
    </message>
    <message>
        <source>Archived on %1: no new program or session until restored.</source>
        <translation>Archiviert am %1: kein neues Programm und keine Sitzung bis zur Wiederherstellung.</translation>
    </message>
    <message>
        <source>measured with a tape</source>
        <translation>mit dem Maßband gemessen</translation>
    </message>
    <message>
        <source>read from the calibration recording %1</source>
        <translation>aus der Kalibrierungsaufnahme %1 gelesen</translation>
    </message>
    <message>
        <source>Body in the games: %1 (height %2 m, shoulder width %3 m, upper arm %4 m, forearm %5 m).</source>
        <translation>Körper in den Spielen: %1 (Größe %2 m, Schulterbreite %3 m, Oberarm %4 m, Unterarm %5 m).</translation>
    </message>
    <message>
        <source>Body in the games: the default body of a %1 m height (not measured).</source>
        <translation>Körper in den Spielen: der Standardkörper einer Größe von %1 m (nicht gemessen).</translation>
    </message>
    <message>
        <source>Body in the games: the default body of a %1 m height (neither height nor body measured).</source>
        <translation>Körper in den Spielen: der Standardkörper einer Größe von %1 m (weder Größe noch Körper gemessen).</translation>
    </message>
    <message>
        <source>Distortion: %1</source>
        <translation>Verzerrung: %1</translation>
    </message>
    <message>
        <source>Distortion: %1, strength %2, action range %3 m</source>
        <translation>Verzerrung: %1, Stärke %2, Wirkungsbereich %3 m</translation>
    </message>
    <message>
        <source>&amp;Questionnaires and scales…</source>
        <translation>&amp;Fragebögen und Skalen…</translation>
    </message>
    <message>
        <source>E&amp;xport…</source>
        <translation>E&amp;xportieren…</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::ProgramPage</name>
    <message>
        <source>&amp;Name:</source>
        <translation>&amp;Name:</translation>
    </message>
    <message>
        <source>&amp;Games:</source>
        <translation>&amp;Spiele:</translation>
    </message>
    <message>
        <source>Sessions a &amp;week:</source>
        <translation>Sitzungen pro &amp;Woche:</translation>
    </message>
    <message>
        <source>&amp;Trials a session:</source>
        <translation>&amp;Versuche pro Sitzung:</translation>
    </message>
    <message>
        <source>Gain &amp;policy:</source>
        <translation>Verstärkungs&amp;regel:</translation>
    </message>
    <message>
        <source>Ga&amp;in (fixed, or the first session):</source>
        <translation>Verstärkun&amp;g (fest, oder erste Sitzung):</translation>
    </message>
    <message>
        <source>&amp;Lowest gain (hindrance limit):</source>
        <translation>&amp;Niedrigste Verstärkung (Hemmungsgrenze):</translation>
    </message>
    <message>
        <source>&amp;Highest gain (amplification limit):</source>
        <translation>&amp;Höchste Verstärkung (Verstärkungsgrenze):</translation>
    </message>
    <message>
        <source>&amp;Save the program</source>
        <translation>Programm &amp;speichern</translation>
    </message>
    <message>
        <source>Program of %1</source>
        <translation>Programm von %1</translation>
    </message>
    <message>
        <source>Reaching program</source>
        <translation>Greifprogramm</translation>
    </message>
    <message>
        <source>Saved: this is now the patient&apos;s active program.</source>
        <translation>Gespeichert: Dies ist jetzt das aktive Programm des Patienten.</translation>
    </message>
    <message>
        <source>&amp;Distortion:</source>
        <translation>&amp;Verzerrung:</translation>
    </message>
    <message>
        <source>&amp;Strength (exponential: no unit; cosine: m):</source>
        <translation>&amp;Stärke (exponentiell: ohne Einheit; Kosinus: m):</translation>
    </message>
    <message>
        <source>&amp;Action range:</source>
        <translation>&amp;Wirkungsbereich:</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::ProgressPage</name>
    <message>
        <source>Gain and detection threshold</source>
        <translation>Verstärkung und Wahrnehmungsschwelle</translation>
    </message>
    <message>
        <source>Success rate</source>
        <translation>Erfolgsquote</translation>
    </message>
    <message>
        <source>Movement time</source>
        <translation>Bewegungszeit</translation>
    </message>
    <message>
        <source>Peak speed</source>
        <translation>Spitzengeschwindigkeit</translation>
    </message>
    <message>
        <source>Smoothness (SPARC)</source>
        <translation>Glätte (SPARC)</translation>
    </message>
    <message>
        <source>Path length ratio</source>
        <translation>Weglängenverhältnis</translation>
    </message>
    <message>
        <source>Progress of %1</source>
        <translation>Verlauf von %1</translation>
    </message>
    <message>
        <source>Gain (dB)</source>
        <translation>Verstärkung (dB)</translation>
    </message>
    <message>
        <source>JND (dB)</source>
        <translation>JND (dB)</translation>
    </message>
    <message>
        <source>Success (%)</source>
        <translation>Erfolg (%)</translation>
    </message>
    <message>
        <source>Movement time (s)</source>
        <translation>Bewegungszeit (s)</translation>
    </message>
    <message>
        <source>Peak speed (m/s)</source>
        <translation>Spitzengeschwindigkeit (m/s)</translation>
    </message>
    <message>
        <source>SPARC</source>
        <translation>SPARC</translation>
    </message>
    <message>
        <source>Sessions</source>
        <translation>Sitzungen</translation>
    </message>
    <message>
        <source>Questionnaires and scales</source>
        <translation>Fragebögen und Skalen</translation>
    </message>
    <message>
        <source>credited</source>
        <translation>angerechnet</translation>
    </message>
    <message>
        <source>No questionnaire or clinical scale is recorded yet.</source>
        <translation>Noch kein Fragebogen und keine klinische Skala erfasst.</translation>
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
        <translation>&amp;Erfassen…</translation>
    </message>
    <message>
        <source>&amp;Instrument:</source>
        <translation>&amp;Instrument:</translation>
    </message>
    <message>
        <source>Date</source>
        <translation>Datum</translation>
    </message>
    <message>
        <source>Side</source>
        <translation>Seite</translation>
    </message>
    <message>
        <source>Scores</source>
        <translation>Werte</translation>
    </message>
    <message>
        <source>Recorded questionnaires and scales</source>
        <translation>Erfasste Fragebögen und Skalen</translation>
    </message>
    <message>
        <source>&amp;Date:</source>
        <translation>&amp;Datum:</translation>
    </message>
    <message>
        <source>Side tested</source>
        <translation>Getestete Seite</translation>
    </message>
    <message>
        <source>Assessor:</source>
        <translation>Untersucher:</translation>
    </message>
    <message>
        <source>&amp;Cancel</source>
        <translation>&amp;Abbrechen</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Speichern</translation>
    </message>
    <message>
        <source>Questionnaires and scales of %1</source>
        <translation>Fragebögen und Skalen von %1</translation>
    </message>
    <message>
        <source>Side &amp;tested:</source>
        <translation>Ge&amp;testete Seite:</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::ScoreNames</name>
    <message>
        <source>Total</source>
        <translation>Gesamt</translation>
    </message>
    <message>
        <source>Ownership</source>
        <translation>Eigentümerschaft</translation>
    </message>
    <message>
        <source>Agency</source>
        <translation>Handlungsurheberschaft</translation>
    </message>
    <message>
        <source>Change</source>
        <translation>Veränderung</translation>
    </message>
    <message>
        <source>Appearance</source>
        <translation>Aussehen</translation>
    </message>
    <message>
        <source>Response</source>
        <translation>Reaktion</translation>
    </message>
    <message>
        <source>Multi-sensory</source>
        <translation>Multisensorisch</translation>
    </message>
    <message>
        <source>Embodiment</source>
        <translation>Verkörperung</translation>
    </message>
    <message>
        <source>Interest/enjoyment</source>
        <translation>Interesse/Vergnügen</translation>
    </message>
    <message>
        <source>Perceived competence</source>
        <translation>Wahrgenommene Kompetenz</translation>
    </message>
    <message>
        <source>Effort/importance</source>
        <translation>Anstrengung/Wichtigkeit</translation>
    </message>
    <message>
        <source>Pressure/tension</source>
        <translation>Druck/Anspannung</translation>
    </message>
    <message>
        <source>A. Shoulder, elbow, forearm</source>
        <translation>A. Schulter, Ellbogen, Unterarm</translation>
    </message>
    <message>
        <source>B. Wrist</source>
        <translation>B. Handgelenk</translation>
    </message>
    <message>
        <source>C. Hand</source>
        <translation>C. Hand</translation>
    </message>
    <message>
        <source>D. Coordination, speed</source>
        <translation>D. Koordination, Geschwindigkeit</translation>
    </message>
    <message>
        <source>Grasp</source>
        <translation>Greifen</translation>
    </message>
    <message>
        <source>Grip</source>
        <translation>Griff</translation>
    </message>
    <message>
        <source>Pinch</source>
        <translation>Pinzettengriff</translation>
    </message>
    <message>
        <source>Gross movement</source>
        <translation>Grobmotorik</translation>
    </message>
    <message>
        <source>Left hand</source>
        <translation>Linke Hand</translation>
    </message>
    <message>
        <source>Right hand</source>
        <translation>Rechte Hand</translation>
    </message>
    <message>
        <source>Detected</source>
        <translation>Erkannt</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::SessionMonitor</name>
    <message>
        <source>Headset (the system&apos;s OpenXR runtime)</source>
        <translation>Headset (die OpenXR-Laufzeit des Systems)</translation>
    </message>
    <message>
        <source>Desktop window</source>
        <translation>Desktop-Fenster</translation>
    </message>
    <message>
        <source>Simulated patient (demonstration)</source>
        <translation>Simulierter Patient (Demonstration)</translation>
    </message>
    <message>
        <source>No session running.</source>
        <translation>Keine laufende Sitzung.</translation>
    </message>
    <message>
        <source>S&amp;top the session</source>
        <translation>Sitzung &amp;beenden</translation>
    </message>
    <message>
        <source>Trials of the running session</source>
        <translation>Durchgänge der laufenden Sitzung</translation>
    </message>
    <message>
        <source>The session could not be planned: %1</source>
        <translation>Die Sitzung konnte nicht geplant werden: %1</translation>
    </message>
    <message>
        <source>Session %1: %2</source>
        <translation>Sitzung %1: %2</translation>
    </message>
    <message>
        <source>Gain in force: %1 (%2)</source>
        <translation>Geltende Verstärkung: %1 (%2)</translation>
    </message>
    <message>
        <source>set by the procedure, trial by trial</source>
        <translation>vom Verfahren festgelegt, Durchgang für Durchgang</translation>
    </message>
    <message>
        <source>Starting the game…</source>
        <translation>Das Spiel wird gestartet…</translation>
    </message>
    <message>
        <source>Stopping: the trial under way is dropped, the committed ones kept…</source>
        <translation>Beenden: Der laufende Durchgang wird verworfen, die gespeicherten bleiben erhalten…</translation>
    </message>
    <message>
        <source>Running.</source>
        <translation>Läuft.</translation>
    </message>
    <message>
        <source>Current target: %1, trial %2</source>
        <translation>Aktuelles Ziel: %1, Durchgang %2</translation>
    </message>
    <message>
        <source>Gain in force: %1</source>
        <translation>Geltende Verstärkung: %1</translation>
    </message>
    <message>
        <source>Trials done: %1 of %2; success: %3</source>
        <translation>Durchgänge: %1 von %2; Erfolg: %3</translation>
    </message>
    <message>
        <source>none yet</source>
        <translation>noch keiner</translation>
    </message>
    <message>
        <source>Session %1.</source>
        <translation>Sitzung %1.</translation>
    </message>
    <message>
        <source>Session %1. %2</source>
        <translation>Sitzung %1. %2</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::SessionPage</name>
    <message>
        <source>Trials of the session</source>
        <translation>Versuche der Sitzung</translation>
    </message>
    <message>
        <source>Hand paths of the selected trial</source>
        <translation>Handwege des gewählten Versuchs</translation>
    </message>
    <message>
        <source>Session of %1 — %2, %3</source>
        <translation>Sitzung vom %1 — %2, %3</translation>
    </message>
    <message>
        <source>No trial selected</source>
        <translation>Kein Versuch gewählt</translation>
    </message>
    <message>
        <source>Hand paths of trial %1 (side view)</source>
        <translation>Handwege von Versuch %1 (Seitenansicht)</translation>
    </message>
    <message>
        <source>Real hand</source>
        <translation>Echte Hand</translation>
    </message>
    <message>
        <source>Displayed hand</source>
        <translation>Angezeigte Hand</translation>
    </message>
    <message>
        <source>Horizontal distance from the start (m)</source>
        <translation>Horizontaler Abstand vom Start (m)</translation>
    </message>
    <message>
        <source>Height (m)</source>
        <translation>Höhe (m)</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::TrialTableModel</name>
    <message>
        <source>reached</source>
        <translation>erreicht</translation>
    </message>
    <message>
        <source>missed</source>
        <translation>verfehlt</translation>
    </message>
    <message>
        <source>noticed</source>
        <translation>bemerkt</translation>
    </message>
    <message>
        <source>unnoticed</source>
        <translation>unbemerkt</translation>
    </message>
    <message>
        <source>Trial</source>
        <translation>Versuch</translation>
    </message>
    <message>
        <source>Outcome</source>
        <translation>Ergebnis</translation>
    </message>
    <message>
        <source>Gain</source>
        <translation>Verstärkung</translation>
    </message>
    <message>
        <source>Movement time (s)</source>
        <translation>Bewegungszeit (s)</translation>
    </message>
    <message>
        <source>Peak speed (m/s)</source>
        <translation>Spitzengeschwindigkeit (m/s)</translation>
    </message>
    <message>
        <source>Path length ratio</source>
        <translation>Weglängenverhältnis</translation>
    </message>
    <message>
        <source>SPARC</source>
        <translation>SPARC</translation>
    </message>
    <message>
        <source>Distortion</source>
        <translation>Verzerrung</translation>
    </message>
</context>
</TS>
