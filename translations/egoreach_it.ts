<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="it_IT">
<context>
    <name>ProgressReport</name>
    <message>
        <source>%1 dB</source>
        <translation>%1 dB</translation>
    </message>
    <message>
        <source>below %1</source>
        <translation>sotto %1</translation>
    </message>
    <message>
        <source>above %1</source>
        <translation>sopra %1</translation>
    </message>
    <message>
        <source>%1 ± %2 dB</source>
        <translation>%1 ± %2 dB</translation>
    </message>
    <message>
        <source>Progress report of %1</source>
        <translation>Rapporto di andamento di %1</translation>
    </message>
    <message>
        <source>EgoReach %1 – progress report</source>
        <translation>EgoReach %1 – rapporto di andamento</translation>
    </message>
    <message>
        <source>Generated %1</source>
        <translation>Generato il %1</translation>
    </message>
    <message>
        <source>Page %1 of %2</source>
        <translation>Pagina %1 di %2</translation>
    </message>
    <message>
        <source>Identified: contains the patient&apos;s name</source>
        <translation>Identificato: contiene il nome del paziente</translation>
    </message>
    <message>
        <source>Pseudonymised</source>
        <translation>Pseudonimizzato</translation>
    </message>
    <message>
        <source>Patient %1</source>
        <translation>Paziente %1</translation>
    </message>
    <message>
        <source>Period %1 to %2</source>
        <translation>Periodo dal %1 al %2</translation>
    </message>
    <message>
        <source>Progress report</source>
        <translation>Rapporto di andamento</translation>
    </message>
    <message>
        <source>Patient: %1</source>
        <translation>Paziente: %1</translation>
    </message>
    <message>
        <source>Name: %1</source>
        <translation>Nome: %1</translation>
    </message>
    <message>
        <source>Birth year: %1</source>
        <translation>Anno di nascita: %1</translation>
    </message>
    <message>
        <source>Affected side: %1</source>
        <translation>Lato colpito: %1</translation>
    </message>
    <message>
        <source>Reporting period: %1 to %2</source>
        <translation>Periodo del rapporto: dal %1 al %2</translation>
    </message>
    <message>
        <source>Sessions in the period: %1</source>
        <translation>Sedute nel periodo: %1</translation>
    </message>
    <message>
        <source>Prescription and gain policy</source>
        <translation>Prescrizione e politica di guadagno</translation>
    </message>
    <message>
        <source>No program was prescribed during the period.</source>
        <translation>Nessun programma è stato prescritto nel periodo.</translation>
    </message>
    <message>
        <source>%1 (from %2%3)</source>
        <translation>%1 (dal %2%3)</translation>
    </message>
    <message>
        <source>, active</source>
        <translation>, attivo</translation>
    </message>
    <message>
        <source>, ended</source>
        <translation>, concluso</translation>
    </message>
    <message>
        <source>Games: %1; %2 sessions per week, %3 trials per session.</source>
        <translation>Giochi: %1; %2 sedute a settimana, %3 prove per seduta.</translation>
    </message>
    <message>
        <source>Gain policy: %1, starting at %2; limits %3 to %4 (the games never leave them).</source>
        <translation>Politica di guadagno: %1, partenza da %2; limiti da %3 a %4 (i giochi non li lasciano mai).</translation>
    </message>
    <message>
        <source>Distortion: %1.</source>
        <translation>Distorsione: %1.</translation>
    </message>
    <message>
        <source>Sessions</source>
        <translation>Sedute</translation>
    </message>
    <message>
        <source>No session in the period.</source>
        <translation>Nessuna seduta nel periodo.</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <source>#</source>
        <translation>n.</translation>
    </message>
    <message>
        <source>Date</source>
        <translation>Data</translation>
    </message>
    <message>
        <source>Game</source>
        <translation>Gioco</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Stato</translation>
    </message>
    <message>
        <source>Trials</source>
        <translation>Prove</translation>
    </message>
    <message>
        <source>Success</source>
        <translation>Successo</translation>
    </message>
    <message>
        <source>Gain</source>
        <translation>Guadagno</translation>
    </message>
    <message>
        <source>Movement time (s)</source>
        <translation>Tempo di movimento (s)</translation>
    </message>
    <message>
        <source>SPARC</source>
        <translation>SPARC</translation>
    </message>
    <message>
        <source>Detection threshold (JND) of each sign</source>
        <translation>Soglia di rilevamento (JND) di ciascun segno</translation>
    </message>
    <message>
        <source>No calibration in the period.</source>
        <translation>Nessuna calibrazione nel periodo.</translation>
    </message>
    <message>
        <source>Amplification and hindrance: the maximum-likelihood fit on every answer of that sign, ± its standard error; a bound when the answers do not locate the JND. Stored: the estimate the gain policy uses.</source>
        <translation>Amplificazione e ostacolo: la stima di massima verosimiglianza su tutte le risposte di quel segno, ± il suo errore standard; un limite quando le risposte non collocano la JND. Memorizzata: la stima che usa la politica di guadagno.</translation>
    </message>
    <message>
        <source>Method</source>
        <translation>Metodo</translation>
    </message>
    <message>
        <source>Stored</source>
        <translation>Memorizzata</translation>
    </message>
    <message>
        <source>Amplification</source>
        <translation>Amplificazione</translation>
    </message>
    <message>
        <source>Hindrance</source>
        <translation>Ostacolo</translation>
    </message>
    <message>
        <source>Answers</source>
        <translation>Risposte</translation>
    </message>
    <message>
        <source>Charts</source>
        <translation>Grafici</translation>
    </message>
    <message>
        <source>Gain and JND over the sessions</source>
        <translation>Guadagno e JND nel corso delle sedute</translation>
    </message>
    <message>
        <source>dB</source>
        <translation>dB</translation>
    </message>
    <message>
        <source>session gain</source>
        <translation>guadagno della seduta</translation>
    </message>
    <message>
        <source>JND (stored)</source>
        <translation>JND (memorizzata)</translation>
    </message>
    <message>
        <source>Success rate</source>
        <translation>Tasso di successo</translation>
    </message>
    <message>
        <source>success (%)</source>
        <translation>successo (%)</translation>
    </message>
    <message>
        <source>success rate</source>
        <translation>tasso di successo</translation>
    </message>
    <message>
        <source>Smoothness (SPARC, closer to 0 is smoother)</source>
        <translation>Fluidità (SPARC, più vicino a 0 è più fluido)</translation>
    </message>
    <message>
        <source>mean SPARC</source>
        <translation>SPARC medio</translation>
    </message>
    <message>
        <source>Movement time</source>
        <translation>Tempo di movimento</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>tempo (s)</translation>
    </message>
    <message>
        <source>mean movement time</source>
        <translation>tempo medio di movimento</translation>
    </message>
    <message>
        <source>Questionnaires and clinical scores</source>
        <translation>Questionari e punteggi clinici</translation>
    </message>
    <message>
        <source>No questionnaire or clinical score in the period.</source>
        <translation>Nessun questionario o punteggio clinico nel periodo.</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>%1 (%2, version %3)</source>
        <translation>%1 (%2, versione %3)</translation>
    </message>
    <message>
        <source>%1 side</source>
        <translation>lato %1</translation>
    </message>
    <message>
        <source>range %1</source>
        <translation>intervallo %1</translation>
    </message>
    <message>
        <source>Unconfirmed: %1</source>
        <translation>Non confermato: %1</translation>
    </message>
    <message>
        <source>%1 further scales are in the CSV and FHIR exports.</source>
        <translation>Altre %1 scale sono negli export CSV e FHIR.</translation>
    </message>
    <message>
        <source>Assessment and plan</source>
        <translation>Valutazione e piano</translation>
    </message>
    <message>
        <source>Assessment</source>
        <translation>Valutazione</translation>
    </message>
    <message>
        <source>Plan</source>
        <translation>Piano</translation>
    </message>
    <message>
        <source>Role: %1</source>
        <translation>Ruolo: %1</translation>
    </message>
    <message>
        <source>Date:</source>
        <translation>Data:</translation>
    </message>
    <message>
        <source>Signature:</source>
        <translation>Firma:</translation>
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
        <translation>sinistro</translation>
    </message>
    <message>
        <source>right</source>
        <translation>destro</translation>
    </message>
    <message>
        <source>both</source>
        <translation>entrambi</translation>
    </message>
    <message>
        <source>none</source>
        <translation>nessuno</translation>
    </message>
    <message>
        <source>left-handed</source>
        <translation>mancino</translation>
    </message>
    <message>
        <source>right-handed</source>
        <translation>destrimano</translation>
    </message>
    <message>
        <source>ambidextrous</source>
        <translation>ambidestro</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>sconosciuto</translation>
    </message>
    <message>
        <source>female</source>
        <translation>femmina</translation>
    </message>
    <message>
        <source>male</source>
        <translation>maschio</translation>
    </message>
    <message>
        <source>other</source>
        <translation>altro</translation>
    </message>
    <message>
        <source>80 % of the JND (unnoticed help)</source>
        <translation>80 % della JND (aiuto non percepito)</translation>
    </message>
    <message>
        <source>performance-based</source>
        <translation>in base alla prestazione</translation>
    </message>
    <message>
        <source>fixed gain</source>
        <translation>guadagno fisso</translation>
    </message>
    <message>
        <source>administrator</source>
        <translation>amministratore</translation>
    </message>
    <message>
        <source>therapist</source>
        <translation>terapista</translation>
    </message>
    <message>
        <source>patient kiosk</source>
        <translation>chiosco paziente</translation>
    </message>
    <message>
        <source>running</source>
        <translation>in corso</translation>
    </message>
    <message>
        <source>completed</source>
        <translation>completata</translation>
    </message>
    <message>
        <source>stopped</source>
        <translation>interrotta dal terapista</translation>
    </message>
    <message>
        <source>interrupted</source>
        <translation>interrotta</translation>
    </message>
    <message>
        <source>Give the program a name.</source>
        <translation>Date un nome al programma.</translation>
    </message>
    <message>
        <source>Choose at least one game.</source>
        <translation>Scegliete almeno un gioco.</translation>
    </message>
    <message>
        <source>Between 1 and 21 sessions a week.</source>
        <translation>Tra 1 e 21 sedute a settimana.</translation>
    </message>
    <message>
        <source>Between 1 and 1000 trials a session.</source>
        <translation>Tra 1 e 1000 prove per seduta.</translation>
    </message>
    <message>
        <source>Choose a gain policy.</source>
        <translation>Scegliete una politica di guadagno.</translation>
    </message>
    <message>
        <source>Between -20 and +20 dB.</source>
        <translation>Tra -20 e +20 dB.</translation>
    </message>
    <message>
        <source>The lowest gain is a hindrance limit: 0 dB or below.</source>
        <translation>Il guadagno minimo è un limite di ostacolo: 0 dB o meno.</translation>
    </message>
    <message>
        <source>The highest gain is an amplification limit: 0 dB or above.</source>
        <translation>Il guadagno massimo è un limite di amplificazione: 0 dB o più.</translation>
    </message>
    <message>
        <source>The gain must lie within the safety limits (%1 to %2).</source>
        <translation>Il guadagno deve restare entro i limiti di sicurezza (da %1 a %2).</translation>
    </message>
    <message>
        <source>This policy needs the patient&apos;s JND: calibrate the patient first.</source>
        <translation>Questa politica richiede la JND del paziente: calibrate prima il paziente.</translation>
    </message>
    <message>
        <source>The gain %1 is above the patient&apos;s JND (%2): the patient will probably notice the distortion.</source>
        <translation>Il guadagno %1 supera la JND del paziente (%2): il paziente noterà probabilmente la distorsione.</translation>
    </message>
    <message>
        <source>The highest gain allowed (%1) is above the patient&apos;s JND (%2).</source>
        <translation>Il guadagno massimo consentito (%1) supera la JND del paziente (%2).</translation>
    </message>
    <message>
        <source>The safety limits cut the policy&apos;s gain: it proposes %1, the limits allow at most %2.</source>
        <translation>I limiti di sicurezza riducono il guadagno della politica: propone %1, i limiti consentono al massimo %2.</translation>
    </message>
    <message>
        <source>The safety limits leave a single gain: a performance-based policy cannot adapt it.</source>
        <translation>I limiti di sicurezza lasciano un solo guadagno: una politica basata sulla prestazione non può adattarlo.</translation>
    </message>
    <message>
        <source>Restoring the database…</source>
        <translation>Ripristino del database in corso…</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>non riuscita</translation>
    </message>
    <message>
        <source>planned</source>
        <translation>pianificata</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>annullata</translation>
    </message>
    <message>
        <source>exponential, near the body</source>
        <translation>esponenziale, vicino al corpo</translation>
    </message>
    <message>
        <source>cosine, near the body</source>
        <translation>coseno, vicino al corpo</translation>
    </message>
    <message>
        <source>uniform gain</source>
        <translation>guadagno uniforme</translation>
    </message>
    <message>
        <source>Choose a distortion function.</source>
        <translation>Scegliete una funzione di distorsione.</translation>
    </message>
    <message>
        <source>Between -%1 and +%1 m.</source>
        <translation>Tra -%1 e +%1 m.</translation>
    </message>
    <message>
        <source>Between -%1 and +%1.</source>
        <translation>Tra -%1 e +%1.</translation>
    </message>
    <message>
        <source>Between %1 and %2 m.</source>
        <translation>Tra %1 e %2 m.</translation>
    </message>
    <message>
        <source>The gain policies adapt a uniform gain: an exponential or cosine distortion takes the fixed policy.</source>
        <translation>Le politiche di guadagno adattano un guadagno uniforme: una distorsione esponenziale o coseno usa la politica fissa.</translation>
    </message>
    <message>
        <source>An exponential or cosine distortion has no uniform gain: set it to 0 dB.</source>
        <translation>Una distorsione esponenziale o coseno non ha guadagno uniforme: impostatelo a 0 dB.</translation>
    </message>
    <message>
        <source>A strength of 0 leaves the movement as it is.</source>
        <translation>Una forza di 0 lascia il movimento com’è.</translation>
    </message>
    <message>
        <source>The cosine strength %1 m is beyond the action range / pi (%2 m): the displayed hand will move backwards while the real hand moves forwards.</source>
        <translation>La forza coseno %1 m supera il raggio d’azione / pi (%2 m): la mano mostrata andrà all’indietro mentre la mano reale avanza.</translation>
    </message>
    <message>
        <source>The distortion amplifies the movement but the safety limits allow no amplification (highest gain %1).</source>
        <translation>La distorsione amplifica il movimento ma i limiti di sicurezza non consentono amplificazione (guadagno massimo %1).</translation>
    </message>
    <message>
        <source>The distortion hinders the movement but the safety limits allow no hindrance (lowest gain %1).</source>
        <translation>La distorsione frena il movimento ma i limiti di sicurezza non consentono frenata (guadagno minimo %1).</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::AdminPage</name>
    <message>
        <source>Administration</source>
        <translation>Amministrazione</translation>
    </message>
    <message>
        <source>&amp;Accounts</source>
        <translation>&amp;Account</translation>
    </message>
    <message>
        <source>Audit &amp;log</source>
        <translation>Registro di &amp;audit</translation>
    </message>
    <message>
        <source>&amp;Database</source>
        <translation>&amp;Database</translation>
    </message>
    <message>
        <source>Accounts</source>
        <translation>Account</translation>
    </message>
    <message>
        <source>&amp;Unlock the selected account</source>
        <translation>&amp;Sblocca l’account selezionato</translation>
    </message>
    <message>
        <source>New account</source>
        <translation>Nuovo account</translation>
    </message>
    <message>
        <source>User &amp;name:</source>
        <translation>&amp;Nome utente:</translation>
    </message>
    <message>
        <source>&amp;Full name:</source>
        <translation>Nome &amp;completo:</translation>
    </message>
    <message>
        <source>&amp;Role:</source>
        <translation>&amp;Ruolo:</translation>
    </message>
    <message>
        <source>&amp;Password:</source>
        <translation>&amp;Password:</translation>
    </message>
    <message>
        <source>Kiosk&apos;s &amp;patient:</source>
        <translation>&amp;Paziente del chiosco:</translation>
    </message>
    <message>
        <source>&amp;Create the account</source>
        <translation>&amp;Crea l’account</translation>
    </message>
    <message>
        <source>%1 is unlocked.</source>
        <translation>%1 è sbloccato.</translation>
    </message>
    <message>
        <source>Filter by user</source>
        <translation>Filtra per utente</translation>
    </message>
    <message>
        <source>Filter by patient number</source>
        <translation>Filtra per numero del paziente</translation>
    </message>
    <message>
        <source>Only between these &amp;dates</source>
        <translation>Solo tra queste &amp;date</translation>
    </message>
    <message>
        <source>From</source>
        <translation>Dal</translation>
    </message>
    <message>
        <source>To (inclusive)</source>
        <translation>Al (incluso)</translation>
    </message>
    <message>
        <source>&amp;User:</source>
        <translation>&amp;Utente:</translation>
    </message>
    <message>
        <source>&amp;Patient number:</source>
        <translation>Numero del &amp;paziente:</translation>
    </message>
    <message>
        <source>From / to:</source>
        <translation>Dal / al:</translation>
    </message>
    <message>
        <source>Audit log</source>
        <translation>Registro di audit</translation>
    </message>
    <message>
        <source>&amp;Back up…</source>
        <translation>&amp;Backup…</translation>
    </message>
    <message>
        <source>&amp;Restore…</source>
        <translation>&amp;Ripristina…</translation>
    </message>
    <message>
        <source>&amp;Check the database</source>
        <translation>&amp;Verifica il database</translation>
    </message>
    <message>
        <source>Back up the database to</source>
        <translation>Salva il backup del database in</translation>
    </message>
    <message>
        <source>SQLite (*.sqlite)</source>
        <translation>SQLite (*.sqlite)</translation>
    </message>
    <message>
        <source>Backed up to %1.</source>
        <translation>Backup salvato in %1.</translation>
    </message>
    <message>
        <source>Restore the database from</source>
        <translation>Ripristina il database da</translation>
    </message>
    <message>
        <source>Restore</source>
        <translation>Ripristina</translation>
    </message>
    <message>
        <source>The database&apos;s content will be replaced by the backup %1. Everyone must sign in again. Continue?</source>
        <translation>Il contenuto del database sarà sostituito dal backup %1. Tutti dovranno accedere di nuovo. Continuare?</translation>
    </message>
    <message>
        <source>User name</source>
        <translation>Nome utente</translation>
    </message>
    <message>
        <source>Full name</source>
        <translation>Nome completo</translation>
    </message>
    <message>
        <source>Role</source>
        <translation>Ruolo</translation>
    </message>
    <message>
        <source>Patient</source>
        <translation>Paziente</translation>
    </message>
    <message>
        <source>State</source>
        <translation>Stato</translation>
    </message>
    <message>
        <source>inactive</source>
        <translation>inattivo</translation>
    </message>
    <message>
        <source>locked</source>
        <translation>bloccato</translation>
    </message>
    <message>
        <source>active</source>
        <translation>attivo</translation>
    </message>
    <message>
        <source>(none: staff account)</source>
        <translation>(nessuno: account del personale)</translation>
    </message>
    <message>
        <source>Database: %1</source>
        <translation>Database: %1</translation>
    </message>
    <message>
        <source>Enter a user name.</source>
        <translation>Inserite un nome utente.</translation>
    </message>
    <message>
        <source>Enter the person&apos;s name.</source>
        <translation>Inserite il nome della persona.</translation>
    </message>
    <message>
        <source>Choose a role.</source>
        <translation>Scegliete un ruolo.</translation>
    </message>
    <message>
        <source>The password needs at least %1 characters.</source>
        <translation>La password deve avere almeno %1 caratteri.</translation>
    </message>
    <message>
        <source>A kiosk account belongs to one patient.</source>
        <translation>Un account chiosco appartiene a un paziente.</translation>
    </message>
    <message>
        <source>Only a kiosk account belongs to a patient.</source>
        <translation>Solo un account chiosco appartiene a un paziente.</translation>
    </message>
    <message>
        <source>This user name is already taken.</source>
        <translation>Questo nome utente è già in uso.</translation>
    </message>
    <message>
        <source>Account %1 created.</source>
        <translation>Account %1 creato.</translation>
    </message>
    <message>
        <source>Backing up the database…</source>
        <translation>Backup del database in corso…</translation>
    </message>
    <message>
        <source>Checking the database…</source>
        <translation>Verifica del database in corso…</translation>
    </message>
    <message>
        <source>The database is intact (schema version %1).</source>
        <translation>Il database è integro (versione dello schema %1).</translation>
    </message>
    <message>
        <source>The database has problems:</source>
        <translation>Il database ha dei problemi:</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::AuditLogModel</name>
    <message>
        <source>When</source>
        <translation>Quando</translation>
    </message>
    <message>
        <source>Who</source>
        <translation>Chi</translation>
    </message>
    <message>
        <source>Action</source>
        <translation>Azione</translation>
    </message>
    <message>
        <source>Table</source>
        <translation>Tabella</translation>
    </message>
    <message>
        <source>Row</source>
        <translation>Riga</translation>
    </message>
    <message>
        <source>Patient</source>
        <translation>Paziente</translation>
    </message>
    <message>
        <source>Details</source>
        <translation>Dettagli</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::CalibrationPage</name>
    <message>
        <source>%1: no answers</source>
        <translation>%1: nessuna risposta</translation>
    </message>
    <message>
        <source>%1: below %2 (%3 answers; every level presented was noticed)</source>
        <translation>%1: sotto %2 (%3 risposte; ogni livello presentato è stato notato)</translation>
    </message>
    <message>
        <source>%1: above %2 (%3 answers; no level presented was noticed)</source>
        <translation>%1: sopra %2 (%3 risposte; nessun livello presentato è stato notato)</translation>
    </message>
    <message>
        <source>%1: %2 ± %3 dB (%4 answers)</source>
        <translation>%1: %2 ± %3 dB (%4 risposte)</translation>
    </message>
    <message>
        <source>Output of the calibration game</source>
        <translation>Output del gioco di calibrazione</translation>
    </message>
    <message>
        <source>Answers and fitted psychometric curves</source>
        <translation>Risposte e curve psicometriche adattate</translation>
    </message>
    <message>
        <source>Calibration of %1</source>
        <translation>Calibrazione di %1</translation>
    </message>
    <message>
        <source>No calibration yet.</source>
        <translation>Nessuna calibrazione finora.</translation>
    </message>
    <message>
        <source>Calibrated %1. JND fitted on every answer:
%2
%3</source>
        <translation>Calibrato il %1. JND adattata su tutte le risposte:
%2
%3</translation>
    </message>
    <message>
        <source>Amplification</source>
        <translation>Amplificazione</translation>
    </message>
    <message>
        <source>Hindrance</source>
        <translation>Ostacolo</translation>
    </message>
    <message>
        <source>Share of answers “I noticed a distortion”</source>
        <translation>Quota di risposte «Ho notato una distorsione»</translation>
    </message>
    <message>
        <source>Distortion |gain| (dB)</source>
        <translation>Distorsione |guadagno| (dB)</translation>
    </message>
    <message>
        <source>P(noticed)</source>
        <translation>P(notata)</translation>
    </message>
    <message>
        <source>%1 answers</source>
        <translation>Risposte: %1</translation>
    </message>
    <message>
        <source>%1 fit</source>
        <translation>Adattamento: %1</translation>
    </message>
    <message>
        <source>Where the calibration is played</source>
        <translation>Dove si svolge la calibrazione</translation>
    </message>
    <message>
        <source>&amp;Start the calibration</source>
        <translation>&amp;Avvia la calibrazione</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::DatabaseLocationForm</name>
    <message>
        <source>Database location (used at the next start)</source>
        <translation>Posizione del database (usata al prossimo avvio)</translation>
    </message>
    <message>
        <source>SQLite file on this computer</source>
        <translation>File SQLite su questo computer</translation>
    </message>
    <message>
        <source>PostgreSQL server (several workstations)</source>
        <translation>Server PostgreSQL (più postazioni)</translation>
    </message>
    <message>
        <source>Keep the password in this user&apos;s password file (%1), readable by this user only</source>
        <translation>Conservare la password nel file delle password di questo utente (%1), leggibile solo da lui</translation>
    </message>
    <message>
        <source>&amp;Kind:</source>
        <translation>&amp;Tipo:</translation>
    </message>
    <message>
        <source>SQLite &amp;file:</source>
        <translation>&amp;File SQLite:</translation>
    </message>
    <message>
        <source>&amp;Server:</source>
        <translation>&amp;Server:</translation>
    </message>
    <message>
        <source>P&amp;ort:</source>
        <translation>P&amp;orta:</translation>
    </message>
    <message>
        <source>Database &amp;name:</source>
        <translation>&amp;Nome del database:</translation>
    </message>
    <message>
        <source>&amp;User:</source>
        <translation>&amp;Utente:</translation>
    </message>
    <message>
        <source>&amp;Password:</source>
        <translation>&amp;Password:</translation>
    </message>
    <message>
        <source>&amp;Test connection</source>
        <translation>&amp;Prova la connessione</translation>
    </message>
    <message>
        <source>S&amp;witch to this database</source>
        <translation>Pa&amp;ssa a questo database</translation>
    </message>
    <message>
        <source>The stored PostgreSQL connection held a password: it was removed from the settings. Give the password below and keep it in the password file, or set PGPASSWORD, then test the connection.</source>
        <translation>La connessione PostgreSQL salvata conteneva una password: è stata rimossa dalle impostazioni. Inserite la password qui sotto e conservatela nel file delle password, oppure impostate PGPASSWORD, poi provate la connessione.</translation>
    </message>
    <message>
        <source>The stored PostgreSQL connection could not be read and was removed: enter the server again.</source>
        <translation>La connessione PostgreSQL salvata non era leggibile ed è stata rimossa: inserite di nuovo il server.</translation>
    </message>
    <message>
        <source>Enter the server&apos;s name or address.</source>
        <translation>Inserite il nome o l’indirizzo del server.</translation>
    </message>
    <message>
        <source>A server name has no spaces, quotes, &apos;;&apos;, &apos;=&apos; or &apos;/&apos;.</source>
        <translation>Un nome di server non ha spazi, virgolette, «;», «=» o «/».</translation>
    </message>
    <message>
        <source>A port is a number from 1 to 65535 (usually 5432).</source>
        <translation>Una porta è un numero da 1 a 65535 (di solito 5432).</translation>
    </message>
    <message>
        <source>Enter the database&apos;s name.</source>
        <translation>Inserite il nome del database.</translation>
    </message>
    <message>
        <source>A database name has no spaces, quotes, &apos;;&apos;, &apos;=&apos; or &apos;/&apos;.</source>
        <translation>Un nome di database non ha spazi, virgolette, «;», «=» o «/».</translation>
    </message>
    <message>
        <source>Enter the user the workstation connects as.</source>
        <translation>Inserite l’utente con cui questa postazione si connette.</translation>
    </message>
    <message>
        <source>A user name has no spaces, quotes, &apos;;&apos;, &apos;=&apos; or &apos;/&apos;.</source>
        <translation>Un nome utente non ha spazi, virgolette, «;», «=» o «/».</translation>
    </message>
    <message>
        <source>A password has no line break.</source>
        <translation>Una password non ha interruzioni di riga.</translation>
    </message>
    <message>
        <source>Enter the password to keep.</source>
        <translation>Inserite la password da conservare.</translation>
    </message>
    <message>
        <source>Correct the fields marked above.</source>
        <translation>Correggete i campi segnalati sopra.</translation>
    </message>
    <message>
        <source>Connecting to %1…</source>
        <translation>Connessione a %1…</translation>
    </message>
    <message>
        <source>The connection failed: %1</source>
        <translation>La connessione non è riuscita: %1</translation>
    </message>
    <message>
        <source>Connected. The database is empty: the next start sets up a new clinic in it (its first administrator, or the demonstration clinic).</source>
        <translation>Connesso. Il database è vuoto: il prossimo avvio vi crea una nuova clinica (il suo primo amministratore, o la clinica dimostrativa).</translation>
    </message>
    <message>
        <source>Connected. The database is at schema version %1: the next start migrates it to version %2, keeping every row. Back it up first.</source>
        <translation>Connesso. Il database è alla versione di schema %1: il prossimo avvio lo migra alla versione %2 conservando ogni riga. Fatene prima un backup.</translation>
    </message>
    <message>
        <source>Connected. The database is at schema version %1, this build&apos;s.</source>
        <translation>Connesso. Il database è alla versione di schema %1, quella di questa versione del programma.</translation>
    </message>
    <message>
        <source>Test the connection first.</source>
        <translation>Provate prima la connessione.</translation>
    </message>
    <message>
        <source>The password could not be kept: %1</source>
        <translation>Non è stato possibile conservare la password: %1</translation>
    </message>
    <message>
        <source>Saved: the dashboard opens %1 at its next start.</source>
        <translation>Salvato: la dashboard apre %1 al prossimo avvio.</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::ExportDialog</name>
    <message>
        <source>Export %1</source>
        <translation>Esporta %1</translation>
    </message>
    <message>
        <source>Progress report (PDF)</source>
        <translation>Rapporto di andamento (PDF)</translation>
    </message>
    <message>
        <source>Tables (CSV, a new folder)</source>
        <translation>Tabelle (CSV, una nuova cartella)</translation>
    </message>
    <message>
        <source>FHIR R4 bundle (JSON)</source>
        <translation>Bundle FHIR R4 (JSON)</translation>
    </message>
    <message>
        <source>&amp;Format:</source>
        <translation>&amp;Formato:</translation>
    </message>
    <message>
        <source>&amp;To:</source>
        <translation>&amp;Al:</translation>
    </message>
    <message>
        <source>Identity:</source>
        <translation>Identità:</translation>
    </message>
    <message>
        <source>Empty: a box to write in on the printed report</source>
        <translation>Vuoto: un riquadro da compilare sul rapporto stampato</translation>
    </message>
    <message>
        <source>&amp;Assessment:</source>
        <translation>&amp;Valutazione:</translation>
    </message>
    <message>
        <source>&amp;Plan:</source>
        <translation>&amp;Piano:</translation>
    </message>
    <message>
        <source>&amp;Browse…</source>
        <translation>Sfog&amp;lia…</translation>
    </message>
    <message>
        <source>&amp;Save to:</source>
        <translation>&amp;Salva in:</translation>
    </message>
    <message>
        <source>Save to</source>
        <translation>Salva in</translation>
    </message>
    <message>
        <source>&amp;Export</source>
        <translation>&amp;Esporta</translation>
    </message>
    <message>
        <source>Export to</source>
        <translation>Esporta in</translation>
    </message>
    <message>
        <source>Only staff can export patient data.</source>
        <translation>Solo il personale può esportare i dati dei pazienti.</translation>
    </message>
    <message>
        <source>The period starts after it ends.</source>
        <translation>Il periodo inizia dopo la sua fine.</translation>
    </message>
    <message>
        <source>Choose where to save the export.</source>
        <translation>Scegli dove salvare l’export.</translation>
    </message>
    <message>
        <source>Exporting %1…</source>
        <translation>Esportazione di %1…</translation>
    </message>
    <message>
        <source>The export failed, nothing was written to %1: %2</source>
        <translation>L’export non è riuscito, nulla è stato scritto in %1: %2</translation>
    </message>
    <message>
        <source>Exported the progress report of %1 to %2 (%3 pages).</source>
        <translation>Rapporto di andamento di %1 esportato in %2 (%3 pagine).</translation>
    </message>
    <message>
        <source>Exported %1 to %2.</source>
        <translation>%1 esportato in %2.</translation>
    </message>
    <message>
        <source>Fro&amp;m:</source>
        <translation>&amp;Dal:</translation>
    </message>
    <message>
        <source>Include the patient&apos;s &amp;name (identified export)</source>
        <translation>Includi il &amp;nome del paziente (export identificato)</translation>
    </message>
    <message>
        <source>S&amp;igned by:</source>
        <translation>F&amp;irmato da:</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::FirstRunDialog</name>
    <message>
        <source>Welcome to EgoReach</source>
        <translation>Benvenuti in EgoReach</translation>
    </message>
    <message>
        <source>There is no clinical database yet. It will be created at:</source>
        <translation>Non esiste ancora un database clinico. Sarà creato qui:</translation>
    </message>
    <message>
        <source>A new clinic with its first administrator</source>
        <translation>Una nuova clinica con il suo primo amministratore</translation>
    </message>
    <message>
        <source>&amp;User name:</source>
        <translation>&amp;Nome utente:</translation>
    </message>
    <message>
        <source>&amp;Password:</source>
        <translation>&amp;Password:</translation>
    </message>
    <message>
        <source>&amp;Repeat the password:</source>
        <translation>&amp;Ripetete la password:</translation>
    </message>
    <message>
        <source>&amp;Create the clinic</source>
        <translation>&amp;Crea la clinica</translation>
    </message>
    <message>
        <source>Or try the product first</source>
        <translation>Oppure provate prima il prodotto</translation>
    </message>
    <message>
        <source>The demonstration clinic has patients with simulated sessions.</source>
        <translation>La clinica dimostrativa ha pazienti con sedute simulate.</translation>
    </message>
    <message>
        <source>Open the &amp;demonstration clinic</source>
        <translation>Apri la clinica &amp;dimostrativa</translation>
    </message>
    <message>
        <source>Demonstration clinic</source>
        <translation>Clinica dimostrativa</translation>
    </message>
    <message>
        <source>Sign in with one of these accounts:
%1</source>
        <translation>Accedete con uno di questi account:
%1</translation>
    </message>
    <message>
        <source>Enter a user name.</source>
        <translation>Inserite un nome utente.</translation>
    </message>
    <message>
        <source>The password needs at least %1 characters.</source>
        <translation>La password deve avere almeno %1 caratteri.</translation>
    </message>
    <message>
        <source>The two passwords differ.</source>
        <translation>Le due password sono diverse.</translation>
    </message>
    <message>
        <source>Building the demonstration clinic…</source>
        <translation>Creazione della clinica dimostrativa…</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::GameProcess</name>
    <message>
        <source>The game could not be started (%1).</source>
        <translation>Non è stato possibile avviare il gioco (%1).</translation>
    </message>
    <message>
        <source>The game stopped unexpectedly (crashed or was killed).</source>
        <translation>Il gioco si è fermato inaspettatamente (arresto anomalo o forzato).</translation>
    </message>
    <message>
        <source>The game ended with an error (exit status %1): %2</source>
        <translation>Il gioco è terminato con un errore (stato di uscita %1): %2</translation>
    </message>
    <message>
        <source>no message</source>
        <translation>nessun messaggio</translation>
    </message>
    <message>
        <source>The session was stopped early; its committed trials are kept.</source>
        <translation>La sessione è stata interrotta prima della fine; le prove registrate sono conservate.</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::InstrumentForm</name>
    <message>
        <source>Official wording of the instrument.</source>
        <translation>Formulazione ufficiale dello strumento.</translation>
    </message>
    <message>
        <source>Item texts in our own words, not the authors&apos; wording.</source>
        <translation>Testi degli item con parole nostre, non la formulazione degli autori.</translation>
    </message>
    <message>
        <source>Unconfirmed in the published sources, the scores depend on it:</source>
        <translation>Non confermato dalle fonti pubblicate, i punteggi ne dipendono:</translation>
    </message>
    <message>
        <source>Scores</source>
        <translation>Punteggi</translation>
    </message>
    <message>
        <source>unconfirmed, see the note above</source>
        <translation>non confermato, vedere la nota sopra</translation>
    </message>
    <message>
        <source>No answer: every item needs one.</source>
        <translation>Nessuna risposta: ogni item ne richiede una.</translation>
    </message>
    <message>
        <source>Some items have no answer.</source>
        <translation>Alcuni item non hanno risposta.</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::ItemInput</name>
    <message>
        <source>not entered</source>
        <translation>non inserito</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::KioskPage</name>
    <message>
        <source>Hello! Today&apos;s exercises</source>
        <translation>Buongiorno! Gli esercizi di oggi</translation>
    </message>
    <message>
        <source>Nothing is prescribed for today. Please ask your therapist.</source>
        <translation>Oggi non è prescritto nulla. Chiedete al vostro terapista.</translation>
    </message>
    <message>
        <source>Start: %1</source>
        <translation>Inizia: %1</translation>
    </message>
    <message>
        <source>Well done, the session is over.</source>
        <translation>Ben fatto, la seduta è finita.</translation>
    </message>
    <message>
        <source>The session is running…</source>
        <translation>La seduta è in corso…</translation>
    </message>
    <message>
        <source>The questionnaire is not available.</source>
        <translation>Il questionario non è disponibile.</translation>
    </message>
    <message>
        <source>Thank you, your answers are saved.</source>
        <translation>Grazie, le sue risposte sono salvate.</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::KioskQuestionnaire</name>
    <message>
        <source>Thank you! Send your answers?</source>
        <translation>Grazie! Inviare le risposte?</translation>
    </message>
    <message>
        <source>You can go back to change an answer.</source>
        <translation>Può tornare indietro per cambiare una risposta.</translation>
    </message>
    <message>
        <source>Back</source>
        <translation>Indietro</translation>
    </message>
    <message>
        <source>Next</source>
        <translation>Avanti</translation>
    </message>
    <message>
        <source>Send my answers</source>
        <translation>Invia le mie risposte</translation>
    </message>
    <message>
        <source>Question %1 of %2</source>
        <translation>Domanda %1 di %2</translation>
    </message>
    <message>
        <source>Please choose an answer.</source>
        <translation>Scelga una risposta, per favore.</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::LockPage</name>
    <message>
        <source>The screen is locked</source>
        <translation>Lo schermo è bloccato</translation>
    </message>
    <message>
        <source>Password</source>
        <translation>Password</translation>
    </message>
    <message>
        <source>&amp;Password:</source>
        <translation>&amp;Password:</translation>
    </message>
    <message>
        <source>&amp;Unlock</source>
        <translation>&amp;Sblocca</translation>
    </message>
    <message>
        <source>S&amp;witch user</source>
        <translation>Ca&amp;mbia utente</translation>
    </message>
    <message>
        <source>Signed in: %1</source>
        <translation>Utente collegato: %1</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::LoginDialog</name>
    <message>
        <source>This account is locked after too many wrong passwords. Try again later or ask an administrator to unlock it.</source>
        <translation>Questo account è bloccato dopo troppe password errate. Riprovate più tardi o chiedete a un amministratore di sbloccarlo.</translation>
    </message>
    <message>
        <source>Wrong user name or password.</source>
        <translation>Nome utente o password errati.</translation>
    </message>
    <message>
        <source>EgoReach — sign in</source>
        <translation>EgoReach — accesso</translation>
    </message>
    <message>
        <source>Sign in with your EgoReach account.</source>
        <translation>Accedete con il vostro account EgoReach.</translation>
    </message>
    <message>
        <source>User name</source>
        <translation>Nome utente</translation>
    </message>
    <message>
        <source>Password</source>
        <translation>Password</translation>
    </message>
    <message>
        <source>&amp;User name:</source>
        <translation>&amp;Nome utente:</translation>
    </message>
    <message>
        <source>&amp;Password:</source>
        <translation>&amp;Password:</translation>
    </message>
    <message>
        <source>&amp;Sign in</source>
        <translation>&amp;Accedi</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Esci</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::MainWindow</name>
    <message>
        <source>EgoReach dashboard</source>
        <translation>Cruscotto EgoReach</translation>
    </message>
    <message>
        <source>Signed in as %1 (%2)</source>
        <translation>Accesso come %1 (%2)</translation>
    </message>
    <message>
        <source>&amp;Dashboard</source>
        <translation>&amp;Cruscotto</translation>
    </message>
    <message>
        <source>&amp;Lock the screen</source>
        <translation>&amp;Blocca lo schermo</translation>
    </message>
    <message>
        <source>&amp;Sign out</source>
        <translation>&amp;Disconnetti</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Esci</translation>
    </message>
    <message>
        <source>&amp;Patients</source>
        <translation>&amp;Pazienti</translation>
    </message>
    <message>
        <source>Patient &amp;list</source>
        <translation>&amp;Elenco dei pazienti</translation>
    </message>
    <message>
        <source>&amp;New patient…</source>
        <translation>&amp;Nuovo paziente…</translation>
    </message>
    <message>
        <source>&amp;Overview</source>
        <translation>&amp;Panoramica</translation>
    </message>
    <message>
        <source>P&amp;rogram</source>
        <translation>P&amp;rogramma</translation>
    </message>
    <message>
        <source>Pro&amp;gress</source>
        <translation>Pro&amp;gressi</translation>
    </message>
    <message>
        <source>&amp;Questionnaires and scales</source>
        <translation>&amp;Questionari e scale</translation>
    </message>
    <message>
        <source>&amp;Administration</source>
        <translation>&amp;Amministrazione</translation>
    </message>
    <message>
        <source>&amp;Accounts, audit log and database</source>
        <translation>&amp;Account, registro di audit e database</translation>
    </message>
    <message>
        <source>&amp;Settings</source>
        <translation>&amp;Impostazioni</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Lingua</translation>
    </message>
    <message>
        <source>The system&apos;s language</source>
        <translation>La lingua del sistema</translation>
    </message>
    <message>
        <source>&amp;Idle time before locking…</source>
        <translation>&amp;Inattività prima del blocco…</translation>
    </message>
    <message>
        <source>Screen lock</source>
        <translation>Blocco dello schermo</translation>
    </message>
    <message>
        <source>Lock the screen after this many idle minutes (0: never):</source>
        <translation>Blocca lo schermo dopo questi minuti di inattività (0: mai):</translation>
    </message>
    <message>
        <source>&amp;Calibration</source>
        <translation>&amp;Calibrazione</translation>
    </message>
    <message>
        <source>Restored from %1. The replaced database is kept as %2.</source>
        <translation>Ripristinato da %1. Il database sostituito è conservato come %2.</translation>
    </message>
    <message>
        <source>(nothing to keep)</source>
        <translation>(niente da conservare)</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::PatientForm</name>
    <message>
        <source>Edit patient</source>
        <translation>Modifica il paziente</translation>
    </message>
    <message>
        <source>New patient</source>
        <translation>Nuovo paziente</translation>
    </message>
    <message>
        <source>optional; identifying, shown only when asked for</source>
        <translation>facoltativo; identificativo, mostrato solo su richiesta</translation>
    </message>
    <message>
        <source>optional, e.g. 1956</source>
        <translation>facoltativo, ad es. 1956</translation>
    </message>
    <message>
        <source>optional, metres, e.g. 1.72</source>
        <translation>facoltativo, in metri, ad es. 1,72</translation>
    </message>
    <message>
        <source>&amp;Pseudonym:</source>
        <translation>&amp;Pseudonimo:</translation>
    </message>
    <message>
        <source>Full &amp;name:</source>
        <translation>&amp;Nome completo:</translation>
    </message>
    <message>
        <source>&amp;Year of birth:</source>
        <translation>&amp;Anno di nascita:</translation>
    </message>
    <message>
        <source>Se&amp;x:</source>
        <translation>Se&amp;sso:</translation>
    </message>
    <message>
        <source>&amp;Handedness:</source>
        <translation>&amp;Lateralità:</translation>
    </message>
    <message>
        <source>&amp;Affected side:</source>
        <translation>Lato &amp;colpito:</translation>
    </message>
    <message>
        <source>H&amp;eight (m):</source>
        <translation>Al&amp;tezza (m):</translation>
    </message>
    <message>
        <source>N&amp;otes:</source>
        <translation>N&amp;ote:</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Salva</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Annulla</translation>
    </message>
    <message>
        <source>Enter a pseudonym.</source>
        <translation>Inserite uno pseudonimo.</translation>
    </message>
    <message>
        <source>Enter a year between %1 and %2.</source>
        <translation>Inserite un anno tra %1 e %2.</translation>
    </message>
    <message>
        <source>Another patient already has this pseudonym.</source>
        <translation>Un altro paziente ha già questo pseudonimo.</translation>
    </message>
    <message>
        <source>A pseudonym has at most %1 characters (an accented letter counts as two).</source>
        <translation>Uno pseudonimo ha al massimo %1 caratteri (una lettera accentata conta due).</translation>
    </message>
    <message>
        <source>Enter the standing height in metres, more than %1 and less than %2.</source>
        <translation>Inserite l’altezza in piedi in metri, più di %1 e meno di %2.</translation>
    </message>
    <message>
        <source>Default body of the height</source>
        <translation>Corpo predefinito dell’altezza</translation>
    </message>
    <message>
        <source>Measured with a tape</source>
        <translation>Misurato con il metro</translation>
    </message>
    <message>
        <source>Read from a calibration recording</source>
        <translation>Letto da una registrazione di calibrazione</translation>
    </message>
    <message>
        <source>metres, shoulder joint to shoulder joint</source>
        <translation>metri, da articolazione della spalla ad articolazione della spalla</translation>
    </message>
    <message>
        <source>metres, shoulder joint to elbow</source>
        <translation>metri, dalla spalla al gomito</translation>
    </message>
    <message>
        <source>metres, elbow to wrist</source>
        <translation>metri, dal gomito al polso</translation>
    </message>
    <message>
        <source>&amp;Read a recording…</source>
        <translation>&amp;Leggi una registrazione…</translation>
    </message>
    <message>
        <source>&amp;Body:</source>
        <translation>&amp;Corpo:</translation>
    </message>
    <message>
        <source>Calibration recording:</source>
        <translation>Registrazione di calibrazione:</translation>
    </message>
    <message>
        <source>Shoulder &amp;width (m):</source>
        <translation>&amp;Larghezza spalle (m):</translation>
    </message>
    <message>
        <source>&amp;Upper arm (m):</source>
        <translation>&amp;Braccio (m):</translation>
    </message>
    <message>
        <source>&amp;Forearm (m):</source>
        <translation>&amp;Avambraccio (m):</translation>
    </message>
    <message>
        <source>Calibration recording</source>
        <translation>Registrazione di calibrazione</translation>
    </message>
    <message>
        <source>BVH recordings (*.bvh)</source>
        <translation>Registrazioni BVH (*.bvh)</translation>
    </message>
    <message>
        <source>No recording read yet.</source>
        <translation>Nessuna registrazione letta finora.</translation>
    </message>
    <message>
        <source>This recording cannot give the body: %1</source>
        <translation>Questa registrazione non può dare il corpo: %1</translation>
    </message>
    <message>
        <source>Read the patient&apos;s calibration recording, or choose another body.</source>
        <translation>Leggete la registrazione di calibrazione del paziente, o scegliete un altro corpo.</translation>
    </message>
    <message>
        <source>A measured body needs the standing height.</source>
        <translation>Un corpo misurato richiede l’altezza in piedi.</translation>
    </message>
    <message>
        <source>Enter the length in metres, more than %1 and less than %2.</source>
        <translation>Inserite la lunghezza in metri, più di %1 e meno di %2.</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::PatientListModel</name>
    <message>
        <source>never</source>
        <translation>mai</translation>
    </message>
    <message>
        <source>Pseudonym</source>
        <translation>Pseudonimo</translation>
    </message>
    <message>
        <source>Affected side</source>
        <translation>Lato colpito</translation>
    </message>
    <message>
        <source>Sessions</source>
        <translation>Sedute</translation>
    </message>
    <message>
        <source>Last session</source>
        <translation>Ultima seduta</translation>
    </message>
    <message>
        <source>%1 (archived)</source>
        <translation>%1 (archiviato)</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::PatientListPage</name>
    <message>
        <source>&amp;Search:</source>
        <translation>&amp;Cerca:</translation>
    </message>
    <message>
        <source>Pseudonym</source>
        <translation>Pseudonimo</translation>
    </message>
    <message>
        <source>Search patients by pseudonym</source>
        <translation>Cerca i pazienti per pseudonimo</translation>
    </message>
    <message>
        <source>&amp;New patient…</source>
        <translation>&amp;Nuovo paziente…</translation>
    </message>
    <message>
        <source>&amp;Open</source>
        <translation>&amp;Apri</translation>
    </message>
    <message>
        <source>Patients</source>
        <translation>Pazienti</translation>
    </message>
    <message>
        <source>Which patients to list</source>
        <translation>Quali pazienti elencare</translation>
    </message>
    <message>
        <source>Patients in care</source>
        <translation>Pazienti in cura</translation>
    </message>
    <message>
        <source>Archived patients</source>
        <translation>Pazienti archiviati</translation>
    </message>
    <message>
        <source>All patients</source>
        <translation>Tutti i pazienti</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::PatientPage</name>
    <message>
        <source>&amp;Edit…</source>
        <translation>&amp;Modifica…</translation>
    </message>
    <message>
        <source>P&amp;rogram…</source>
        <translation>P&amp;rogramma…</translation>
    </message>
    <message>
        <source>Pro&amp;gress</source>
        <translation>Pro&amp;gressi</translation>
    </message>
    <message>
        <source>Active program</source>
        <translation>Programma attivo</translation>
    </message>
    <message>
        <source>Detection threshold (JND)</source>
        <translation>Soglia di rilevamento (JND)</translation>
    </message>
    <message>
        <source>Next session&apos;s gain</source>
        <translation>Guadagno della prossima seduta</translation>
    </message>
    <message>
        <source>Last sessions</source>
        <translation>Ultime sedute</translation>
    </message>
    <message>
        <source>born %1</source>
        <translation>nato/a nel %1</translation>
    </message>
    <message>
        <source>affected side: %1</source>
        <translation>lato colpito: %1</translation>
    </message>
    <message>
        <source>height %1 m</source>
        <translation>altezza %1 m</translation>
    </message>
    <message>
        <source>%1
Games: %2
%3 sessions a week, %4 trials each
Policy: %5
Safety limits: %6 to %7</source>
        <translation>%1
Giochi: %2
%3 sedute a settimana, %4 prove ciascuna
Politica: %5
Limiti di sicurezza: da %6 a %7</translation>
    </message>
    <message>
        <source>No program prescribed.</source>
        <translation>Nessun programma prescritto.</translation>
    </message>
    <message>
        <source>below %1 (noticed at every level presented)</source>
        <translation>sotto %1 (notato a ogni livello presentato)</translation>
    </message>
    <message>
        <source>above %1 (unnoticed at every level presented)</source>
        <translation>sopra %1 (non notato a nessun livello presentato)</translation>
    </message>
    <message>
        <source>Amplification: %1
Hindrance: not measured
Calibrated %2</source>
        <translation>Amplificazione: %1
Ostacolo: non misurato
Calibrato il %2</translation>
    </message>
    <message>
        <source>Not calibrated yet.</source>
        <translation>Non ancora calibrato.</translation>
    </message>
    <message>
        <source>Unknown</source>
        <translation>Sconosciuto</translation>
    </message>
    <message>
        <source>No gain can be chosen yet</source>
        <translation>Non si può ancora scegliere un guadagno</translation>
    </message>
    <message>
        <source>Started</source>
        <translation>Inizio</translation>
    </message>
    <message>
        <source>Game</source>
        <translation>Gioco</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Stato</translation>
    </message>
    <message>
        <source>Trials</source>
        <translation>Prove</translation>
    </message>
    <message>
        <source>Success</source>
        <translation>Successo</translation>
    </message>
    <message>
        <source>Mean gain</source>
        <translation>Guadagno medio</translation>
    </message>
    <message>
        <source>80 % of the amplification JND (%1) gives %2.</source>
        <translation>L’80 % della JND di amplificazione (%1) dà %2.</translation>
    </message>
    <message>
        <source>Performance-based: the first session starts at %1.</source>
        <translation>In base alla prestazione: la prima seduta inizia a %1.</translation>
    </message>
    <message>
        <source>Performance-based: after %1 successes in %2 trials at %3, the policy proposes %4.</source>
        <translation>In base alla prestazione: dopo %1 successi in %2 prove a %3, la politica propone %4.</translation>
    </message>
    <message>
        <source>The program&apos;s fixed gain: %1.</source>
        <translation>Il guadagno fisso del programma: %1.</translation>
    </message>
    <message>
        <source>The safety limits (%1 to %2, at most %3 of change from the last session) bring it to %4.</source>
        <translation>I limiti di sicurezza (da %1 a %2, al massimo %3 di variazione dall’ultima seduta) lo portano a %4.</translation>
    </message>
    <message>
        <source>&amp;Calibration…</source>
        <translation>&amp;Calibrazione…</translation>
    </message>
    <message>
        <source>Session</source>
        <translation>Sessione</translation>
    </message>
    <message>
        <source>Game of the session</source>
        <translation>Gioco della sessione</translation>
    </message>
    <message>
        <source>Where the session is played</source>
        <translation>Dove si svolge la sessione</translation>
    </message>
    <message>
        <source>&amp;Start the session</source>
        <translation>&amp;Avvia la sessione</translation>
    </message>
    <message>
        <source>Archive %1? The record is kept and exported, but the patient leaves the list and gets no new program or session until restored.</source>
        <translation>Archiviare %1? La cartella è conservata ed esportata, ma il paziente lascia l’elenco e non riceve nuovi programmi né sedute finché non viene ripristinato.</translation>
    </message>
    <message>
        <source>Restore %1 to the patients in care?</source>
        <translation>Riportare %1 tra i pazienti in cura?</translation>
    </message>
    <message>
        <source>Archive the patient</source>
        <translation>Archiviare il paziente</translation>
    </message>
    <message>
        <source>Restore the patient</source>
        <translation>Ripristinare il paziente</translation>
    </message>
    <message>
        <source>Res&amp;tore</source>
        <translation>Ripris&amp;tina</translation>
    </message>
    <message>
        <source>&amp;Archive…</source>
        <translation>&amp;Archivia…</translation>
    </message>
    <message>
        <source>Archived on %1: no new program or session until restored.</source>
        <translation>Archiviato il %1: nessun nuovo programma né seduta fino al ripristino.</translation>
    </message>
    <message>
        <source>measured with a tape</source>
        <translation>misurato con il metro</translation>
    </message>
    <message>
        <source>read from the calibration recording %1</source>
        <translation>letto dalla registrazione di calibrazione %1</translation>
    </message>
    <message>
        <source>Body in the games: %1 (height %2 m, shoulder width %3 m, upper arm %4 m, forearm %5 m).</source>
        <translation>Corpo nei giochi: %1 (altezza %2 m, larghezza spalle %3 m, braccio %4 m, avambraccio %5 m).</translation>
    </message>
    <message>
        <source>Body in the games: the default body of a %1 m height (not measured).</source>
        <translation>Corpo nei giochi: il corpo predefinito di un’altezza di %1 m (non misurato).</translation>
    </message>
    <message>
        <source>Body in the games: the default body of a %1 m height (neither height nor body measured).</source>
        <translation>Corpo nei giochi: il corpo predefinito di un’altezza di %1 m (né altezza né corpo misurati).</translation>
    </message>
    <message>
        <source>Distortion: %1</source>
        <translation>Distorsione: %1</translation>
    </message>
    <message>
        <source>Distortion: %1, strength %2, action range %3 m</source>
        <translation>Distorsione: %1, forza %2, raggio d’azione %3 m</translation>
    </message>
    <message>
        <source>&amp;Questionnaires and scales…</source>
        <translation>&amp;Questionari e scale…</translation>
    </message>
    <message>
        <source>E&amp;xport…</source>
        <translation>&amp;Esporta…</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::ProgramPage</name>
    <message>
        <source>&amp;Name:</source>
        <translation>&amp;Nome:</translation>
    </message>
    <message>
        <source>&amp;Games:</source>
        <translation>&amp;Giochi:</translation>
    </message>
    <message>
        <source>Sessions a &amp;week:</source>
        <translation>Sedute a &amp;settimana:</translation>
    </message>
    <message>
        <source>&amp;Trials a session:</source>
        <translation>&amp;Prove per seduta:</translation>
    </message>
    <message>
        <source>Gain &amp;policy:</source>
        <translation>&amp;Politica di guadagno:</translation>
    </message>
    <message>
        <source>Ga&amp;in (fixed, or the first session):</source>
        <translation>Guada&amp;gno (fisso, o della prima seduta):</translation>
    </message>
    <message>
        <source>&amp;Lowest gain (hindrance limit):</source>
        <translation>Guadagno &amp;minimo (limite di ostacolo):</translation>
    </message>
    <message>
        <source>&amp;Highest gain (amplification limit):</source>
        <translation>Guadagno mass&amp;imo (limite di amplificazione):</translation>
    </message>
    <message>
        <source>&amp;Save the program</source>
        <translation>&amp;Salva il programma</translation>
    </message>
    <message>
        <source>Program of %1</source>
        <translation>Programma di %1</translation>
    </message>
    <message>
        <source>Reaching program</source>
        <translation>Programma di raggiungimento</translation>
    </message>
    <message>
        <source>Saved: this is now the patient&apos;s active program.</source>
        <translation>Salvato: ora è il programma attivo del paziente.</translation>
    </message>
    <message>
        <source>&amp;Distortion:</source>
        <translation>&amp;Distorsione:</translation>
    </message>
    <message>
        <source>&amp;Strength (exponential: no unit; cosine: m):</source>
        <translation>&amp;Forza (esponenziale: senza unità; coseno: m):</translation>
    </message>
    <message>
        <source>&amp;Action range:</source>
        <translation>&amp;Raggio d’azione:</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::ProgressPage</name>
    <message>
        <source>Gain and detection threshold</source>
        <translation>Guadagno e soglia di rilevamento</translation>
    </message>
    <message>
        <source>Success rate</source>
        <translation>Tasso di successo</translation>
    </message>
    <message>
        <source>Movement time</source>
        <translation>Tempo di movimento</translation>
    </message>
    <message>
        <source>Peak speed</source>
        <translation>Velocità di picco</translation>
    </message>
    <message>
        <source>Smoothness (SPARC)</source>
        <translation>Fluidità (SPARC)</translation>
    </message>
    <message>
        <source>Path length ratio</source>
        <translation>Rapporto di lunghezza del percorso</translation>
    </message>
    <message>
        <source>Progress of %1</source>
        <translation>Progressi di %1</translation>
    </message>
    <message>
        <source>Gain (dB)</source>
        <translation>Guadagno (dB)</translation>
    </message>
    <message>
        <source>JND (dB)</source>
        <translation>JND (dB)</translation>
    </message>
    <message>
        <source>Success (%)</source>
        <translation>Successo (%)</translation>
    </message>
    <message>
        <source>Movement time (s)</source>
        <translation>Tempo di movimento (s)</translation>
    </message>
    <message>
        <source>Peak speed (m/s)</source>
        <translation>Velocità di picco (m/s)</translation>
    </message>
    <message>
        <source>SPARC</source>
        <translation>SPARC</translation>
    </message>
    <message>
        <source>Sessions</source>
        <translation>Sedute</translation>
    </message>
    <message>
        <source>Questionnaires and scales</source>
        <translation>Questionari e scale</translation>
    </message>
    <message>
        <source>credited</source>
        <translation>accreditato</translation>
    </message>
    <message>
        <source>No questionnaire or clinical scale is recorded yet.</source>
        <translation>Nessun questionario o scala clinica ancora registrato.</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::QuestionnairesPage</name>
    <message>
        <source>Instrument</source>
        <translation>Strumento</translation>
    </message>
    <message>
        <source>&amp;Enter…</source>
        <translation>&amp;Inserisci…</translation>
    </message>
    <message>
        <source>&amp;Instrument:</source>
        <translation>S&amp;trumento:</translation>
    </message>
    <message>
        <source>Date</source>
        <translation>Data</translation>
    </message>
    <message>
        <source>Side</source>
        <translation>Lato</translation>
    </message>
    <message>
        <source>Scores</source>
        <translation>Punteggi</translation>
    </message>
    <message>
        <source>Recorded questionnaires and scales</source>
        <translation>Questionari e scale registrati</translation>
    </message>
    <message>
        <source>&amp;Date:</source>
        <translation>&amp;Data:</translation>
    </message>
    <message>
        <source>Side tested</source>
        <translation>Lato testato</translation>
    </message>
    <message>
        <source>Assessor:</source>
        <translation>Valutatore:</translation>
    </message>
    <message>
        <source>&amp;Cancel</source>
        <translation>&amp;Annulla</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Salva</translation>
    </message>
    <message>
        <source>Questionnaires and scales of %1</source>
        <translation>Questionari e scale di %1</translation>
    </message>
    <message>
        <source>Side &amp;tested:</source>
        <translation>Lato &amp;testato:</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::ScoreNames</name>
    <message>
        <source>Total</source>
        <translation>Totale</translation>
    </message>
    <message>
        <source>Ownership</source>
        <translation>Appartenenza</translation>
    </message>
    <message>
        <source>Agency</source>
        <translation>Agentività</translation>
    </message>
    <message>
        <source>Change</source>
        <translation>Cambiamento</translation>
    </message>
    <message>
        <source>Appearance</source>
        <translation>Aspetto</translation>
    </message>
    <message>
        <source>Response</source>
        <translation>Risposta</translation>
    </message>
    <message>
        <source>Multi-sensory</source>
        <translation>Multisensoriale</translation>
    </message>
    <message>
        <source>Embodiment</source>
        <translation>Incarnazione</translation>
    </message>
    <message>
        <source>Interest/enjoyment</source>
        <translation>Interesse/piacere</translation>
    </message>
    <message>
        <source>Perceived competence</source>
        <translation>Competenza percepita</translation>
    </message>
    <message>
        <source>Effort/importance</source>
        <translation>Impegno/importanza</translation>
    </message>
    <message>
        <source>Pressure/tension</source>
        <translation>Pressione/tensione</translation>
    </message>
    <message>
        <source>A. Shoulder, elbow, forearm</source>
        <translation>A. Spalla, gomito, avambraccio</translation>
    </message>
    <message>
        <source>B. Wrist</source>
        <translation>B. Polso</translation>
    </message>
    <message>
        <source>C. Hand</source>
        <translation>C. Mano</translation>
    </message>
    <message>
        <source>D. Coordination, speed</source>
        <translation>D. Coordinazione, velocità</translation>
    </message>
    <message>
        <source>Grasp</source>
        <translation>Presa</translation>
    </message>
    <message>
        <source>Grip</source>
        <translation>Impugnatura</translation>
    </message>
    <message>
        <source>Pinch</source>
        <translation>Pinza</translation>
    </message>
    <message>
        <source>Gross movement</source>
        <translation>Movimento grossolano</translation>
    </message>
    <message>
        <source>Left hand</source>
        <translation>Mano sinistra</translation>
    </message>
    <message>
        <source>Right hand</source>
        <translation>Mano destra</translation>
    </message>
    <message>
        <source>Detected</source>
        <translation>Rilevato</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::SessionMonitor</name>
    <message>
        <source>Headset (the system&apos;s OpenXR runtime)</source>
        <translation>Visore (il runtime OpenXR del sistema)</translation>
    </message>
    <message>
        <source>Desktop window</source>
        <translation>Finestra del desktop</translation>
    </message>
    <message>
        <source>Simulated patient (demonstration)</source>
        <translation>Paziente simulato (dimostrazione)</translation>
    </message>
    <message>
        <source>No session running.</source>
        <translation>Nessuna sessione in corso.</translation>
    </message>
    <message>
        <source>S&amp;top the session</source>
        <translation>&amp;Ferma la sessione</translation>
    </message>
    <message>
        <source>Trials of the running session</source>
        <translation>Prove della sessione in corso</translation>
    </message>
    <message>
        <source>The session could not be planned: %1</source>
        <translation>Non è stato possibile pianificare la sessione: %1</translation>
    </message>
    <message>
        <source>Session %1: %2</source>
        <translation>Sessione %1: %2</translation>
    </message>
    <message>
        <source>Gain in force: %1 (%2)</source>
        <translation>Guadagno in vigore: %1 (%2)</translation>
    </message>
    <message>
        <source>set by the procedure, trial by trial</source>
        <translation>stabilito dalla procedura, prova per prova</translation>
    </message>
    <message>
        <source>Starting the game…</source>
        <translation>Avvio del gioco…</translation>
    </message>
    <message>
        <source>Stopping: the trial under way is dropped, the committed ones kept…</source>
        <translation>Arresto: la prova in corso viene scartata, quelle registrate sono conservate…</translation>
    </message>
    <message>
        <source>Running.</source>
        <translation>In corso.</translation>
    </message>
    <message>
        <source>Current target: %1, trial %2</source>
        <translation>Bersaglio attuale: %1, prova %2</translation>
    </message>
    <message>
        <source>Gain in force: %1</source>
        <translation>Guadagno in vigore: %1</translation>
    </message>
    <message>
        <source>Trials done: %1 of %2; success: %3</source>
        <translation>Prove svolte: %1 su %2; successo: %3</translation>
    </message>
    <message>
        <source>none yet</source>
        <translation>ancora nessuno</translation>
    </message>
    <message>
        <source>Session %1.</source>
        <translation>Sessione %1.</translation>
    </message>
    <message>
        <source>Session %1. %2</source>
        <translation>Sessione %1. %2</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::SessionPage</name>
    <message>
        <source>Trials of the session</source>
        <translation>Prove della seduta</translation>
    </message>
    <message>
        <source>Hand paths of the selected trial</source>
        <translation>Percorsi della mano della prova selezionata</translation>
    </message>
    <message>
        <source>Session of %1 — %2, %3</source>
        <translation>Seduta del %1 — %2, %3</translation>
    </message>
    <message>
        <source>No trial selected</source>
        <translation>Nessuna prova selezionata</translation>
    </message>
    <message>
        <source>Hand paths of trial %1 (side view)</source>
        <translation>Percorsi della mano della prova %1 (vista laterale)</translation>
    </message>
    <message>
        <source>Real hand</source>
        <translation>Mano reale</translation>
    </message>
    <message>
        <source>Displayed hand</source>
        <translation>Mano mostrata</translation>
    </message>
    <message>
        <source>Horizontal distance from the start (m)</source>
        <translation>Distanza orizzontale dalla partenza (m)</translation>
    </message>
    <message>
        <source>Height (m)</source>
        <translation>Altezza (m)</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::TrialTableModel</name>
    <message>
        <source>reached</source>
        <translation>raggiunto</translation>
    </message>
    <message>
        <source>missed</source>
        <translation>mancato</translation>
    </message>
    <message>
        <source>noticed</source>
        <translation>notata</translation>
    </message>
    <message>
        <source>unnoticed</source>
        <translation>non notata</translation>
    </message>
    <message>
        <source>Trial</source>
        <translation>Prova</translation>
    </message>
    <message>
        <source>Outcome</source>
        <translation>Esito</translation>
    </message>
    <message>
        <source>Gain</source>
        <translation>Guadagno</translation>
    </message>
    <message>
        <source>Movement time (s)</source>
        <translation>Tempo di movimento (s)</translation>
    </message>
    <message>
        <source>Peak speed (m/s)</source>
        <translation>Velocità di picco (m/s)</translation>
    </message>
    <message>
        <source>Path length ratio</source>
        <translation>Rapporto di lunghezza del percorso</translation>
    </message>
    <message>
        <source>SPARC</source>
        <translation>SPARC</translation>
    </message>
    <message>
        <source>Distortion</source>
        <translation>Distorsione</translation>
    </message>
</context>
</TS>
